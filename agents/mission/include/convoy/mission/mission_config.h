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
  double control_period_s = 0.1;         ///< helm, behaviours and frontseat run at this period
  double task_time_s = 1.0;              ///< when the ground station posts the waypoint task
  double duration_s = 1200.0;            ///< hard stop; a run also ends when the leader completes
  std::uint64_t seed = 1;

  /// Validates every part and the cross-field rules (unique vehicle names, at least two
  /// vehicles, ...). Throws convoy::ConfigError naming the key and the value.
  void validate() const;
};

}  // namespace convoy::mission
