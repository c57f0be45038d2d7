#include "convoy/agent/agent_params.h"

#include "convoy/common/validation.h"
#include "convoy/fleet/sanitize.h"

namespace convoy::agent {

using fleet::kMaxCoordinateM;

void ReturnParams::validate() const {
  if (home) {
    require_in_range("agent.return.home.x_m", home->x_m, -kMaxCoordinateM, kMaxCoordinateM);
    require_in_range("agent.return.home.y_m", home->y_m, -kMaxCoordinateM, kMaxCoordinateM);
  }
  require_in_range("agent.return.speed_mps", speed_mps, 0.1, 2.0);
  require_in_range("agent.return.approach_speed_mps", approach_speed_mps, 0.1, speed_mps);
  require_positive("agent.return.arrive_radius_m", arrive_radius_m);
  if (slip_radius_m < arrive_radius_m) {
    fail_config("agent.return.slip_radius_m", slip_radius_m,
                "must be at least agent.return.arrive_radius_m");
  }
  if (hold_radius_m <= slip_radius_m) {
    fail_config("agent.return.hold_radius_m", hold_radius_m,
                "must be larger than agent.return.slip_radius_m");
  }
  if (approach_radius_m <= slip_radius_m) {
    fail_config("agent.return.approach_radius_m", approach_radius_m,
                "must be larger than agent.return.slip_radius_m");
  }
}

void AgentParams::validate() const {
  if (!fleet::valid_vehicle_name(name)) {
    throw ConfigError("agent.name = " + quote_value(name) + ": must be 1-64 of [A-Za-z0-9_-]");
  }
  waypoint.validate();
  convoy_pd.validate();
  baseline.validate();
  collision_avoidance.validate();
  safety_guard.validate();
  require_non_negative("agent.lost_run_on_s", lost_run_on_s);
  op_region.validate();
  auction.validate();
  frontseat.validate();
  return_home.validate();
  require_positive("agent.in_range_tolerance_m", in_range_tolerance_m);
  require_positive("agent.node_report_period_s", node_report_period_s);
  require_positive("agent.status_period_s", status_period_s);
  require_positive("agent.contact_timeout_s", contact_timeout_s);
  require_positive("agent.contact_silent_s", contact_silent_s);
  if (contact_silent_s > contact_timeout_s) {
    fail_config("agent.contact_silent_s", contact_silent_s, "must be <= agent.contact_timeout_s");
  }
  require_positive("agent.peer_lost_timeout_s", peer_lost_timeout_s);
  if (!(target_lost_timeout_s > contact_silent_s && target_lost_timeout_s <= peer_lost_timeout_s)) {
    fail_config("agent.target_lost_timeout_s", target_lost_timeout_s,
                "must be > agent.contact_silent_s and <= agent.peer_lost_timeout_s");
  }
}

}  // namespace convoy::agent
