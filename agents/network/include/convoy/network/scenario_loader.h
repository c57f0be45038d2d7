#pragma once
// Reading a network scenario file (idl/network_scenario.proto in text format). Every error is
// a ConfigError whose what() is one line naming the file, the line where known, the key and
// the value: "missions/network/x.pbtxt:12: phase[1].link[0].loss = 1.5: must be in [0, 1]".

#include <string>

#include "convoy/network/scenario.h"

namespace convoy::network {

/// Reads, resolves host sets in and validates the scenario at `path`.
Scenario load_scenario(const std::string& path);
/// The same from text; `source` names it in messages.
Scenario parse_scenario(const std::string& text, const std::string& source);

}  // namespace convoy::network
