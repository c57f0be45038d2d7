#pragma once
// Reading a sweep matrix file (idl/sweep.proto in text format). Every error is a ConfigError
// whose what() is one line naming the file, the line where known, the field and the value:
//   "missions/sweep/calm.pbtxt:9: circuit[1].points = \"1,2\": needs at least 2 points"

#include <string>

#include "convoy/sweep/sweep_matrix.h"

namespace convoy::sweep {

/// Reads and validates the matrix at `path`.
Matrix load_matrix(const std::string& path);
/// The same from text; `source` names it in messages.
Matrix parse_matrix(const std::string& text, const std::string& source);

}  // namespace convoy::sweep
