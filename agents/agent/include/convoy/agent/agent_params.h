#pragma once
// The parameters of one vehicle's autonomy (agent.h), as plain validated structs: what a
// mission gives each vehicle (convoy/mission/mission_options.h: agent_params_for). Kept apart
// from the Agent so that reading a mission links no autonomy.

#include <optional>
#include <string>

#include "convoy/auction/auction_params.h"
#include "convoy/behaviours/params.h"
#include "convoy/common/point2.h"
#include "convoy/frontseat/frontseat.h"

namespace convoy::agent {

/// Going home on a return command.
struct ReturnParams {
  std::optional<Point2> home;       ///< default: where the vehicle first had navigation
  double speed_mps = 1.0;           ///< on the way home
  double approach_radius_m = 12.0;  ///< from this far off home ...
  double approach_speed_mps = 0.5;  ///< ... it slows to this
  double arrive_radius_m = 2.0;     ///< home is reached inside this radius ...
  double slip_radius_m = 4.0;       ///< ... or inside this one once the range starts to grow
  double hold_radius_m = 6.0;       ///< a vehicle at home drifted beyond this drives back
  void validate() const;            ///< throws convoy::ConfigError naming agent.return.<field>
};

struct AgentParams {
  std::string name;
  behaviours::Policy policy = behaviours::Policy::kPdPsc;
  behaviours::WaypointParams waypoint;  ///< capture/slip/lead; the route comes with the task
  behaviours::ConvoyPdParams convoy_pd;
  behaviours::BaselineParams baseline;
  behaviours::CollisionAvoidanceParams collision_avoidance;
  behaviours::OpRegionParams op_region;
  auction::AuctionParams auction;
  frontseat::FrontseatParams frontseat;
  ReturnParams return_home;
  behaviours::SafetyGuardParams safety_guard;
  bool helm_speed_between_steps = false;  ///< helm::Helm::set_speed_between_steps
  /// A convoying follower with |r_e| within this is in range (its status' in_range).
  double in_range_tolerance_m = 4.0;
  double node_report_period_s = 0.5;
  double status_period_s = 1.0;
  double contact_timeout_s = 10.0;  ///< contacts silent this long are forgotten
  /// A contact silent this long (two report periods) may have stopped: until heard again or
  /// declared lost it is also an unseen obstacle where it may have stopped (see
  /// lost_run_on_s), besides the hull dead-reckoned on. Later, a follower 7 m behind a target
  /// that died has no room left to stop short of it with room to turn.
  double contact_silent_s = 1.0;
  /// A convoy member silent this long (sim s) is declared lost, as when the network reports
  /// its participant gone: it leaves the chain and its follower closes up on the one ahead.
  /// It stays an obstacle where it was last seen.
  double peer_lost_timeout_s = 8.0;
  /// ... and a direct neighbour in the chain (target or follower) while the others are still
  /// heard (it alone is cut off or dead): sooner, so that its follower closes up on the one
  /// ahead (or leads on) before it has fallen far behind. Above contact_silent_s, at most
  /// peer_lost_timeout_s.
  double target_lost_timeout_s = 3.0;
  /// A lost vehicle may have run on at its last speed this long before it stopped (report
  /// period 0.5 s + stale-command timeout 1 s + coasting 1.3 s), and at least half as long
  /// (coasting): it is an unseen obstacle along that stretch of its heading, as is a contact
  /// silent for contact_silent_s.
  double lost_run_on_s = 3.0;
  void validate() const;  ///< throws convoy::ConfigError
};

}  // namespace convoy::agent
