#include "convoy/sweep/sweep_loader.h"

#include <map>

#include <fmt/core.h>

#include "convoy/common/text_proto.h"
#include "convoy/common/validation.h"
#include "convoy/mission/mission_loader.h"
#include "sweep.pb.h"

namespace convoy::sweep {

namespace {

namespace pb = convoy::sweep_pb;
using google::protobuf::TextFormat;

behaviours::Policy policy_of(int value, const std::string& key) {
  switch (value) {
    case convoy::mission_pb::Mission::BASELINE: return behaviours::Policy::kBaseline;
    case convoy::mission_pb::Mission::PD: return behaviours::Policy::kPd;
    case convoy::mission_pb::Mission::PD_PSC: return behaviours::Policy::kPdPsc;
    default:
      throw ConfigError(key + " = " + std::to_string(value) +
                        ": not a policy (BASELINE, PD, PD_PSC)");
  }
}

// The longest field path in `lines` that starts the message's "KEY = ..." or "KEY: ...".
int line_of_message(const std::map<std::string, int>& lines, const std::string& message) {
  const std::size_t end = message.find_first_of(" :");
  std::string key = message.substr(0, end);
  while (!key.empty()) {
    const auto it = lines.find(key);
    if (it != lines.end()) return it->second;
    const std::size_t cut = key.find_last_of(".[");
    if (cut == std::string::npos) break;
    key.resize(cut);
  }
  return 0;
}

Matrix read(const pb::Matrix& file) {
  Matrix m;
  m.name = file.name();
  m.mission_path = file.has_mission() ? file.mission() : "missions/stress_circuit.pbtxt";
  for (int i = 0; i < file.circuit_size(); ++i) {
    const pb::Circuit& c = file.circuit(i);
    const std::string key = "circuit[" + std::to_string(i) + "].points";
    m.circuits.push_back({c.name(), c.has_points() ? mission::parse_point_string(c.points(), key)
                                                   : std::vector<Point2>{}});
  }
  m.agents.assign(file.agents().begin(), file.agents().end());
  if (file.has_seed_first()) {
    if (file.seed_first() < 0) fail_config("seed_first", file.seed_first(), "must be >= 0");
    m.seed_first = static_cast<std::uint64_t>(file.seed_first());
  }
  if (file.has_seed_count()) m.seed_count = file.seed_count();
  if (file.wind_mps_size() > 0) m.wind_mps.assign(file.wind_mps().begin(), file.wind_mps().end());
  for (int i = 0; i < file.policy_size(); ++i) {
    m.policies.push_back(policy_of(file.policy(i), "policy[" + std::to_string(i) + "]"));
  }
  m.validate();
  return m;
}

}  // namespace

Matrix parse_matrix(const std::string& text, const std::string& source) {
  pb::Matrix file;
  TextFormat::ParseInfoTree tree;
  try {
    parse_text_proto(text, source, file, &tree);
  } catch (const TextProtoError& e) {
    throw ConfigError(e.what());
  }
  try {
    return read(file);
  } catch (const ConfigError& e) {
    const int line = line_of_message(field_lines(file, tree), e.what());
    throw ConfigError(line > 0 ? fmt::format("{}:{}: {}", source, line, e.what())
                               : fmt::format("{}: {}", source, e.what()));
  }
}

Matrix load_matrix(const std::string& path) {
  std::string text;
  try {
    text = read_text_file(path);
  } catch (const TextProtoError& e) {
    throw ConfigError(e.what());
  }
  return parse_matrix(text, path);
}

}  // namespace convoy::sweep
