#pragma once
// The deterministic single-process convoy run: N agents, N Heron hulls and the in-memory fleet
// bus on one virtual clock, faster than real time. The ground station's part is played by a
// bus endpoint "gs" that posts the mission's waypoint task at task_time_s. The run ends when
// the leader finishes its route (the metrics cover task to finish) or at duration_s. Same mission,
// options and seed: the same numbers.

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "convoy/agent/agent.h"
#include "convoy/fleet/memory_bus.h"
#include "convoy/metrics/run_result.h"
#include "convoy/mission/mission_config.h"
#include "convoy/mission/mission_options.h"
#include "convoy/network/scenario.h"

namespace convoy::runner {

/// A ground command the runner's "gs" endpoint sends at a sim time.
struct ScheduledCommand {
  double at_s = 0.0;
  fleet::GroundCommand command;
};

/// Parses "KIND@T" or "KIND@T:VEHICLE" (KIND halt, resume or return; T sim seconds >= 0), as
/// convoy_bench's --command takes it. Throws convoy::ConfigError naming `key` and the text.
ScheduledCommand parse_scheduled_command(const std::string& text, const std::string& key);

/// A vehicle whose autonomy dies at a sim time (a killed agent process): from then on its hull
/// gets zero thrust and it neither hears nor says anything.
struct ScheduledFailure {
  std::string vehicle;
  double at_s = 0.0;
};

/// Parses "VEHICLE@T" (T sim seconds >= 0), as convoy_bench's --kill takes it. Throws
/// convoy::ConfigError naming `key` and the text.
ScheduledFailure parse_scheduled_failure(const std::string& text, const std::string& key);

/// The mission's options (mission_options.h) and how to run it.
struct RunOptions : mission::MissionOptions {
  double sample_period_s = 0.5;  ///< track sampling for the metrics
  /// Ground commands to send, in any order (each gets a command id if it has none).
  std::vector<ScheduledCommand> commands;
  /// Agents that die during the run; a name not in the mission is a ConfigError.
  std::vector<ScheduledFailure> failures;
  /// A network scenario (missions/network/) applied to the in-memory bus on top of the
  /// mission's comms model: its rules judge each message as the DDS decorator judges a
  /// datagram (the runner's "gs" endpoint is the ground_station host). Sim time throughout.
  std::optional<network::Scenario> network;
  /// Run to the mission's duration even after the leader finished its route (to watch a
  /// return home, say).
  bool run_full_duration = false;
  /// Also record every vehicle's decisions at each sample (RunResult::decisions).
  bool record_decisions = false;
  /// Called now and then with the fraction of the mission done (for a progress bar).
  std::function<void(double)> progress;
};

/// What one vehicle's autonomy had decided at a sample time: its role, the convoy behaviour's
/// view (valid only for a follower with a known target) and the helm's choice. For tuning and
/// for finding out why a vehicle did what it did; the metrics do not use it.
struct DecisionSample {
  double t_s = 0.0;
  std::string vehicle;
  agent::Role role = agent::Role::kIdle;
  fleet::Activity activity = fleet::Activity::kIdle;
  bool halted = false;
  std::string target;    ///< empty unless following
  std::string follower;  ///< whom it forwards trajectory points to (empty: nobody)
  int rank = 0;          ///< place in the convoy, 0 for the leader
  bool follow_valid = false;
  std::size_t queue_length = 0;
  double range_along_m = 0.0;  ///< the follower's own range estimate along its queue
  double range_error_m = 0.0;
  double convoy_course_deg = 0.0;  ///< what the convoy behaviour asked for
  double convoy_speed_mps = 0.0;
  double helm_course_deg = 0.0;  ///< what the helm chose from every objective
  double helm_speed_mps = 0.0;
  double commanded_course_deg = 0.0;  ///< what went to the frontseat (safety guard, stops)
  double commanded_speed_mps = 0.0;
  double crab_deg = 0.0;        ///< the frontseat's crab allowance
  bool guard_slowed = false;    ///< the safety guard slowed the helm's speed
  bool guard_turned = false;    ///< ... or turned to another course
  bool guard_pivot = false;     ///< ... turning on the spot to it first
  int objectives = 0;           ///< behaviours that spoke
  std::string all_stop_reason;  ///< empty unless the helm stopped the vehicle
};

/// How long the convoy took to come back together after a network scenario's phase that cut
/// links ended (its heal).
struct Rejoin {
  double heal_s = 0.0;
  /// Sim s after heal_s until one vehicle led and every other was a convoying follower in
  /// range (by its own estimate) for kRejoinHoldS on end; nullopt: never in the run.
  std::optional<double> back_after_s;
};
/// How long the convoy must stay together to count as back (as the network sweep judges it).
inline constexpr double kRejoinHoldS = 10.0;

/// A run's measurements, and what every vehicle decided when RunOptions::record_decisions.
struct RunResult : metrics::RunResult {
  std::vector<DecisionSample> decisions;  ///< time order
  std::vector<Rejoin> rejoins;            ///< one per heal of a cut in RunOptions::network
};

/// Runs one mission. Throws convoy::ConfigError on an invalid mission or options.
RunResult run_convoy(const mission::MissionConfig& mission, const RunOptions& options);

}  // namespace convoy::runner
