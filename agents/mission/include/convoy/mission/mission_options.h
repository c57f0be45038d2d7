#pragma once
// Changes a run makes to a mission file's settings (command-line options of convoy_bench, the
// agents, the sim server and the ground station), applied the same way everywhere, and the
// parameters of one vehicle's autonomy in a mission: the same in every process that runs it.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "convoy/agent/agent_params.h"
#include "convoy/common/point2.h"
#include "convoy/mission/mission_config.h"

namespace convoy::mission {

struct MissionOptions {
  std::optional<behaviours::Policy> policy;      ///< default: the mission's
  std::optional<int> agents;                     ///< total vehicles; extras placed automatically
  std::optional<std::vector<Point2>> waypoints;  ///< replaces the circuit
  std::optional<int> laps;
  std::optional<std::uint64_t> seed;
  std::optional<double> loss;       ///< comms drop fraction
  std::optional<double> latency_s;  ///< comms latency
  std::optional<double> wind_mps;   ///< mean wind speed (gust std = 0.14 x mean when set)
  /// Place every vehicle afresh in a start cluster drawn from the run's seed (see
  /// apply_options), instead of at the mission's starts: a sweep's random starts.
  bool random_starts = false;
};

/// The mission with the options applied (what a run actually uses); validated. Vehicles beyond
/// the mission's are named v06, v07, ... and placed in the start area's box (grown by 10 m), at
/// least 5 m from every other, with random headings: deterministic for the mission's seed.
/// With random_starts, every vehicle (the mission's names first, then v06, ...) is drawn that
/// way instead, in a box about the mission's start area scaled so that each vehicle has as much
/// room as the mission's own start gives one (side x sqrt(N / mission's N) when N is larger).
/// Throws convoy::ConfigError.
MissionConfig apply_options(const MissionConfig& mission, const MissionOptions& options);

/// The agent parameters of vehicle `name` in mission m.
agent::AgentParams agent_params_for(const MissionConfig& m, const std::string& name);

}  // namespace convoy::mission
