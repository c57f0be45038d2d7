#pragma once
// Reads a mission file (protobuf text format, schema idl/mission.proto) into a validated
// MissionConfig. Absent fields keep the C++ defaults; unknown fields, syntax errors and
// invalid values are errors.
//
// Every error is a MissionError whose what() is one line naming the file and, where known,
// the line:
//   FILE:LINE:COL: MESSAGE            syntax errors and unknown fields (from the text parser)
//   FILE:LINE: FIELD = VALUE: RULE    invalid values; FIELD is the mission-file field path,
//                                     e.g. "laps", "gains.kp1", "vehicle[1].name"
//   FILE: FIELD = VALUE: RULE         invalid values of fields absent from the file (a default
//                                     broken by a cross-field rule)
//   FILE: cannot open: REASON         the file cannot be read
// Lines and columns count from 1.

#include <stdexcept>
#include <string>
#include <vector>

#include "convoy/behaviours/params.h"
#include "convoy/mission/mission_config.h"

namespace convoy::mission {

/// A mission file that cannot be read, parsed or validated; what() is one line (see above).
class MissionError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Reads, parses and validates the mission file at path; FILE in messages is path.
/// Throws MissionError.
MissionConfig load_mission(const std::string& path);

/// Parses and validates mission text; FILE in messages is source_name. Throws MissionError.
MissionConfig parse_mission(const std::string& text, const std::string& source_name);

/// One parameter field of the mission file as the schema (idl/mission.proto) declares it, with
/// the C++ default and rule of the parameter(s) it sets.
struct SchemaField {
  std::string field;              ///< path in the file, e.g. "gains.kp1"
  std::vector<std::string> keys;  ///< MissionConfig parameters it sets, e.g. "convoy_pd.kp1"
  std::string type;               ///< double, int32, uint64, bool, string, enum
  std::string default_value;      ///< of the (first) parameter
  std::string rule;               ///< its field rule ("> 0", "in [0, 1]", ...), "" if none
  std::string used_by;            ///< policies that use it ("" every one, "none": the policy's)
};

/// Every parameter field of the schema, in file order (structure such as vehicles and point
/// lists left out). Throws std::logic_error if the schema names a parameter this build lacks.
std::vector<SchemaField> mission_schema();

/// Parses a MOOS-style point list "x,y:x,y:..." (metres, x east, y north), with optional
/// spaces around numbers and separators, e.g. "-68,-136 : 47,-118 : 120,-47". Empty or blank
/// text gives no points. Throws convoy::ConfigError "KEY = \"TOKEN\": RULE" naming key and the
/// first bad point (empty, not exactly two numbers, or not finite).
std::vector<behaviours::Point2> parse_point_string(const std::string& text, const std::string& key);

}  // namespace convoy::mission
