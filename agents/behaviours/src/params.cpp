#include "convoy/behaviours/params.h"

#include <string>

#include "convoy/common/validation.h"

namespace convoy::behaviours {

Policy policy_from_string(const std::string& text, const std::string& key) {
  for (Policy p : {Policy::kBaseline, Policy::kPd, Policy::kPdPsc}) {
    if (text == to_string(p)) return p;
  }
  throw ConfigError(key + " = " + quote_value(text) + ": must be baseline, pd or pd_psc");
}

const char* to_string(Policy policy) {
  switch (policy) {
    case Policy::kBaseline: return "baseline";
    case Policy::kPd: return "pd";
    case Policy::kPdPsc: return "pd_psc";
  }
  return "unknown";
}

namespace {

void validate_points(const std::string& key, const std::vector<Point2>& points) {
  for (std::size_t i = 0; i < points.size(); ++i) {
    const std::string k = key + "[" + std::to_string(i) + "]";
    require_in_range(k + ".x_m", points[i].x_m, -1e6, 1e6);
    require_in_range(k + ".y_m", points[i].y_m, -1e6, 1e6);
  }
}

}  // namespace

void WaypointParams::validate(const std::string& p) const {
  if (points.empty()) fail_config(p + ".points", 0.0, "needs at least one point");
  validate_points(p + ".points", points);
  if (laps < 1) fail_config(p + ".laps", laps, "must be >= 1");
  if (laps > 1 && points.size() < 2) {
    fail_config(p + ".laps", laps, "more than one lap needs a circuit of at least 2 points");
  }
  require_in_range(p + ".speed_mps", speed_mps, 0.1, 2.0);
  require_positive(p + ".capture_radius_m", capture_radius_m);
  require_positive(p + ".slip_radius_m", slip_radius_m);
  if (slip_radius_m < capture_radius_m) {
    fail_config(p + ".slip_radius_m", slip_radius_m, "must be >= capture_radius_m");
  }
  require_non_negative(p + ".lead_distance_m", lead_distance_m);
  require_positive(p + ".priority", priority);
}

void ConvoyPdParams::validate(const std::string& p) const {
  require_in_range(p + ".nominal_speed_mps", nominal_speed_mps, 0.1, 2.0);
  require_in_range(p + ".max_speed_mps", max_speed_mps, 0.1, 2.0);
  if (max_speed_mps < nominal_speed_mps) {
    fail_config(p + ".max_speed_mps", max_speed_mps, "must be >= nominal_speed_mps");
  }
  require_positive(p + ".ideal_range_m", ideal_range_m);
  require_in_range(p + ".point_spacing_m", point_spacing_m, 0.05, 50.0);
  require_non_negative(p + ".full_stop_range_m", full_stop_range_m);
  if (full_stop_range_m >= ideal_range_m) {
    fail_config(p + ".full_stop_range_m", full_stop_range_m, "must be < ideal_range_m");
  }
  require_positive(p + ".capture_range_m", capture_range_m);
  require_positive(p + ".slip_range_m", slip_range_m);
  if (slip_range_m < capture_range_m) {
    fail_config(p + ".slip_range_m", slip_range_m, "must be >= capture_range_m");
  }
  require_positive(p + ".max_lag_m", max_lag_m);
  require_non_negative(p + ".kp1", kp1);
  require_non_negative(p + ".kp2", kp2);
  require_non_negative(p + ".kd1", kd1);
  require_non_negative(p + ".kd2", kd2);
  if (coupling_case != 2 && coupling_case != 3) {
    fail_config(p + ".coupling_case", coupling_case, "must be 2 (case II) or 3 (case III)");
  }
  require_non_negative(p + ".kpc_lead", kpc_lead);
  require_non_negative(p + ".kdc_lead", kdc_lead);
  require_non_negative(p + ".kpc_trail", kpc_trail);
  require_non_negative(p + ".kdc_trail", kdc_trail);
  // The authors' rule: trailing coupling must not outweigh the own range term.
  if (coupling && kp1 - 2.0 * kpc_trail < 0.0) {
    fail_config(p + ".kpc_trail", kpc_trail, "must satisfy kp1 - 2 * kpc_trail >= 0");
  }
  require_positive(p + ".neighbour_timeout_s", neighbour_timeout_s);
  require_positive(p + ".coupling_error_limit_m", coupling_error_limit_m);
  require_positive(p + ".error_publish_period_s", error_publish_period_s);
  require_positive(p + ".turn_rate_time_constant_s", turn_rate_time_constant_s);
  require_in_range(p + ".empty_queue_speed_fraction", empty_queue_speed_fraction, 0.0, 1.0);
  require_non_negative(p + ".empty_queue_hold_range_m", empty_queue_hold_range_m);
  if (empty_queue_hold_range_m < full_stop_range_m) {
    fail_config(p + ".empty_queue_hold_range_m", empty_queue_hold_range_m,
                "must be >= full_stop_range_m");
  }
  require_in_range(p + ".course_base_width_deg", course_base_width_deg, 1.0, 180.0);
  require_in_range(p + ".course_lookahead_m", course_lookahead_m, 0.0, 50.0);
  require_in_range(p + ".course_extension_chord_m", course_extension_chord_m, 0.0, 50.0);
  require_in_range(p + ".join_turn_lead_m", join_turn_lead_m, 0.0, 100.0);
  require_positive(p + ".priority", priority);
}

void BaselineParams::validate(const std::string& p) const {
  require_non_negative(p + ".full_stop_range_m", full_stop_range_m);
  require_positive(p + ".slower_range_m", slower_range_m);
  require_positive(p + ".ideal_range_m", ideal_range_m);
  require_positive(p + ".faster_range_m", faster_range_m);
  require_positive(p + ".full_lag_range_m", full_lag_range_m);
  if (!(full_stop_range_m < slower_range_m && slower_range_m <= ideal_range_m &&
        ideal_range_m <= faster_range_m && faster_range_m < full_lag_range_m)) {
    fail_config(p + ".slower_range_m", slower_range_m,
                "ranges must satisfy full_stop < slower <= ideal <= faster < full_lag");
  }
  require_non_negative(p + ".lag_speed_delta_mps", lag_speed_delta_mps);
  require_positive(p + ".lead_speed_window_s", lead_speed_window_s);
  require_positive(p + ".inter_mark_range_m", inter_mark_range_m);
  require_positive(p + ".capture_range_m", capture_range_m);
  require_positive(p + ".slip_range_m", slip_range_m);
  require_positive(p + ".tail_length_max_m", tail_length_max_m);
  require_in_range(p + ".max_speed_mps", max_speed_mps, 0.1, 2.0);
  require_non_negative(p + ".hold_range_m", hold_range_m);
  require_in_range(p + ".course_base_width_deg", course_base_width_deg, 1.0, 180.0);
  require_positive(p + ".priority", priority);
}

void CollisionAvoidanceParams::validate(const std::string& p) const {
  require_positive(p + ".outer_range_m", outer_range_m);
  require_positive(p + ".inner_range_m", inner_range_m);
  if (inner_range_m > outer_range_m) {
    fail_config(p + ".inner_range_m", inner_range_m, "must be <= outer_range_m");
  }
  require_positive(p + ".completed_range_m", completed_range_m);
  if (completed_range_m < outer_range_m) {
    fail_config(p + ".completed_range_m", completed_range_m, "must be >= outer_range_m");
  }
  require_non_negative(p + ".min_util_cpa_m", min_util_cpa_m);
  require_positive(p + ".max_util_cpa_m", max_util_cpa_m);
  if (max_util_cpa_m <= min_util_cpa_m) {
    fail_config(p + ".max_util_cpa_m", max_util_cpa_m, "must be > min_util_cpa_m");
  }
  require_positive(p + ".horizon_s", horizon_s);
  require_non_negative(p + ".committed_time_s", committed_time_s);
  require_in_range(p + ".turn_rate_degps", turn_rate_degps, 0.0, 360.0);
  if (committed_time_s > horizon_s) {
    fail_config(p + ".committed_time_s", committed_time_s, "must be <= horizon_s");
  }
  require_positive(p + ".contact_timeout_s", contact_timeout_s);
  require_positive(p + ".priority", priority);
}

void OpRegionParams::validate(const std::string& p) const {
  if (!polygon.empty() && polygon.size() < 3) {
    fail_config(p + ".polygon", static_cast<double>(polygon.size()),
                "needs at least 3 vertices (or none)");
  }
  validate_points(p + ".polygon", polygon);
  require_positive(p + ".priority", priority);
  if (!(recover_course_tolerance_deg >= 0.0 && recover_course_tolerance_deg < 90.0)) {
    fail_config(p + ".recover_course_tolerance_deg", recover_course_tolerance_deg,
                "must be in [0, 90)");
  }
}

void SafetyGuardParams::validate(const std::string& p) const {
  require_positive(p + ".clear_distance_m", clear_distance_m);
  require_positive(p + ".escape_distance_m", escape_distance_m);
  if (escape_distance_m > clear_distance_m) {
    fail_config(p + ".escape_distance_m", escape_distance_m, "must be <= clear_distance_m");
  }
  if (escape_range_m < clear_distance_m) {
    fail_config(p + ".escape_range_m", escape_range_m, "must be >= clear_distance_m");
  }
  require_positive(p + ".horizon_s", horizon_s);
  require_positive(p + ".step_s", step_s);
  if (step_s > horizon_s) fail_config(p + ".step_s", step_s, "must be <= horizon_s");
  require_positive(p + ".speed_time_constant_s", speed_time_constant_s);
  require_positive(p + ".min_turn_radius_m", min_turn_radius_m);
  require_non_negative(p + ".turn_radius_per_speed_s", turn_radius_per_speed_s);
  require_in_range(p + ".max_turn_rate_degps", max_turn_rate_degps, 1e-3, 360.0);
  require_non_negative(p + ".turn_time_constant_s", turn_time_constant_s);
  require_positive(p + ".speed_step_mps", speed_step_mps);
  require_non_negative(p + ".creep_speed_mps", creep_speed_mps);
  require_in_range(p + ".course_step_deg", course_step_deg, 0.1, 90.0);
  require_positive(p + ".contact_timeout_s", contact_timeout_s);
  require_positive(p + ".pivot_rate_degps", pivot_rate_degps);
  require_positive(p + ".pivot_time_constant_s", pivot_time_constant_s);
  require_non_negative(p + ".pivot_max_speed_mps", pivot_max_speed_mps);
  require_in_range(p + ".pivot_done_deg", pivot_done_deg, 1.0, 90.0);
}

}  // namespace convoy::behaviours
