#pragma once
// Reading protobuf text-format files (missions, network scenarios) with one-line errors that
// name the file, the line and the column. Its own library (convoy_text_proto): it needs
// protobuf, which the rest of common does not.

#include <map>
#include <stdexcept>
#include <string>

#include <google/protobuf/text_format.h>

namespace convoy {

/// A file that cannot be read or parsed; what() is one line: "FILE[:LINE:COL]: reason".
class TextProtoError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// The whole file. Throws TextProtoError("PATH: cannot open: REASON").
std::string read_text_file(const std::string& path);

/// Parses `text` into `message` (cleared first), recording where each field is in `tree` when
/// given. Throws TextProtoError("SOURCE:LINE:COL: parser message") at the first error.
void parse_text_proto(const std::string& text, const std::string& source,
                      google::protobuf::Message& message,
                      google::protobuf::TextFormat::ParseInfoTree* tree);

/// The line (1-based) of every field present in a parsed file, by field path: "laps",
/// "gains.kp1", "vehicle[1].name", and "vehicle" for the first element of a repeated field.
std::map<std::string, int> field_lines(const google::protobuf::Message& message,
                                       const google::protobuf::TextFormat::ParseInfoTree& tree);

}  // namespace convoy
