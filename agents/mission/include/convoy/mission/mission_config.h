#pragma once
// Everything one convoy mission needs, as plain validated structs. Filled from a protobuf
// text-format mission file by load_mission() (mission_loader.h) or built in code by tests.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "convoy/auction/auction_params.h"
#include "convoy/behaviours/params.h"
#include "convoy/common/environment_params.h"
#include "convoy/fleet/comms_params.h"
#include "convoy/frontseat/frontseat.h"

namespace convoy::mission {

struct VehicleStart {
  std::string name;
  double x_m = 0.0;
  double y_m = 0.0;
  double heading_deg = 0.0;
  double start_s = 0.0;        ///< the agent comes online at this sim time (single-process runs)
  std::optional<Point2> home;  ///< where a return command sends it; default: the start
};

/// A mission-file field that only some policies use, as the loader found it set.
struct PolicyScopedField {
  std::string where;  ///< "FILE:LINE"
  std::string field;  ///< its path in the file, e.g. "gains.kp1"
  /// The policies that use it; empty: the policy itself decides it (the file's value is ignored).
  std::vector<behaviours::Policy> used_by;
};

struct MissionConfig {
  std::string name = "mission";
  std::vector<VehicleStart> vehicles;
  /// The circuit, laps, leader speed (= convoy_pd.nominal_speed_mps) and capture radius.
  behaviours::WaypointParams waypoint;
  behaviours::Policy policy = behaviours::Policy::kPdPsc;
  behaviours::ConvoyPdParams convoy_pd;
  behaviours::BaselineParams baseline;
  behaviours::CollisionAvoidanceParams collision_avoidance;
  behaviours::OpRegionParams op_region;  ///< empty polygon: none
  EnvironmentParams environment;
  fleet::CommsParams comms;
  auction::AuctionParams auction;
  frontseat::FrontseatParams frontseat;  ///< control_period_s below overrides its own
  behaviours::SafetyGuardParams safety_guard;
  bool helm_speed_between_steps = false;  ///< helm::Helm::set_speed_between_steps
  double control_period_s = 0.1;          ///< helm, behaviours and frontseat run at this period
  double task_time_s = 1.0;               ///< when the ground station posts the waypoint task
  double duration_s = 1200.0;             ///< hard stop; a run also ends when the leader completes
  std::uint64_t seed = 1;
  /// Fields of the mission file that only some policies use (filled by the loader).
  std::vector<PolicyScopedField> policy_scoped;

  /// The scalar parameters by key ("convoy_pd.kp1"), for the loader (param_fields.h). Each
  /// part's rules are its own validate()'s.
  template <class S, class V>
  static void fields(S& s, V&& v) {
    v("name", s.name);
    v("policy", s.policy);
    v("waypoint", s.waypoint);
    v("convoy_pd", s.convoy_pd);
    v("baseline", s.baseline);
    v("collision_avoidance", s.collision_avoidance);
    v("op_region", s.op_region);
    v("environment", s.environment);
    v("comms", s.comms);
    v("auction", s.auction);
    v("frontseat", s.frontseat);
    v("safety_guard", s.safety_guard);
    v("helm_speed_between_steps", s.helm_speed_between_steps);
    v("control_period_s", s.control_period_s);
    v("task_time_s", s.task_time_s);
    v("duration_s", s.duration_s);
    v("seed", s.seed);
  }

  /// Validates every part and the cross-field rules (unique vehicle names, at least two
  /// vehicles, ...). Throws convoy::ConfigError naming the key and the value.
  void validate() const;
};

/// One line per field of the mission file that the mission's policy does not use:
/// "FILE:LINE: warning: FIELD is not used by policy P (only by ...)", or "... is ignored: the
/// policy decides it". Tools print them on stderr; nothing is ignored silently.
std::vector<std::string> ignored_field_warnings(const MissionConfig& mission);

}  // namespace convoy::mission
