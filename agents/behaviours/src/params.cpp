#include "convoy/behaviours/params.h"

#include <string>

#include "convoy/common/polygon.h"
#include "convoy/common/validation.h"

namespace convoy::behaviours {

Policy policy_from_string(const std::string& text, const std::string& key) {
  for (Policy p : {Policy::kBaseline, Policy::kPd, Policy::kPdPsc}) {
    if (text == to_string(p)) return p;
  }
  throw ConfigError(key + " = " + quote_value(text) + ": must be baseline, pd or pd_psc");
}

bool from_string(std::string_view text, Policy& out) {
  for (Policy p : {Policy::kBaseline, Policy::kPd, Policy::kPdPsc}) {
    if (text == to_string(p)) {
      out = p;
      return true;
    }
  }
  return false;
}

const char* to_string(OpRegionMode mode) {
  switch (mode) {
    case OpRegionMode::kAllStop: return "all_stop";
    case OpRegionMode::kRecover: return "recover";
  }
  return "unknown";
}

bool from_string(std::string_view text, OpRegionMode& out) {
  for (OpRegionMode m : {OpRegionMode::kAllStop, OpRegionMode::kRecover}) {
    if (text == to_string(m)) {
      out = m;
      return true;
    }
  }
  return false;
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
  check_fields(p, *this);
  if (points.empty()) fail_config(p + ".points", 0.0, "needs at least one point");
  validate_points(p + ".points", points);
  if (laps < 1) fail_config(p + ".laps", laps, "must be >= 1");
  if (laps > 1 && points.size() < 2) {
    fail_config(p + ".laps", laps, "more than one lap needs a circuit of at least 2 points");
  }
  if (slip_radius_m < capture_radius_m) {
    fail_config(p + ".slip_radius_m", slip_radius_m, "must be >= capture_radius_m");
  }
}

void ConvoyPdParams::validate(const std::string& p) const {
  check_fields(p, *this);
  if (max_speed_mps < nominal_speed_mps) {
    fail_config(p + ".max_speed_mps", max_speed_mps, "must be >= nominal_speed_mps");
  }
  if (full_stop_range_m >= ideal_range_m) {
    fail_config(p + ".full_stop_range_m", full_stop_range_m, "must be < ideal_range_m");
  }
  if (slip_range_m < capture_range_m) {
    fail_config(p + ".slip_range_m", slip_range_m, "must be >= capture_range_m");
  }
  if (coupling_case != 2 && coupling_case != 3) {
    fail_config(p + ".coupling_case", coupling_case, "must be 2 (case II) or 3 (case III)");
  }
  // The authors' rule: trailing coupling must not outweigh the own range term.
  if (coupling && kp1 - 2.0 * kpc_trail < 0.0) {
    fail_config(p + ".kpc_trail", kpc_trail, "must satisfy kp1 - 2 * kpc_trail >= 0");
  }
  if (empty_queue_hold_range_m < full_stop_range_m) {
    fail_config(p + ".empty_queue_hold_range_m", empty_queue_hold_range_m,
                "must be >= full_stop_range_m");
  }
}

void BaselineParams::validate(const std::string& p) const {
  check_fields(p, *this);
  if (!(full_stop_range_m < slower_range_m && slower_range_m <= ideal_range_m &&
        ideal_range_m <= faster_range_m && faster_range_m < full_lag_range_m)) {
    fail_config(p + ".slower_range_m", slower_range_m,
                "ranges must satisfy full_stop < slower <= ideal <= faster < full_lag");
  }
  if (inter_mark_range_m >= tail_length_max_m) {
    fail_config(p + ".inter_mark_range_m", inter_mark_range_m, "must be < tail_length_max_m");
  }
}

void CollisionAvoidanceParams::validate(const std::string& p) const {
  check_fields(p, *this);
  if (inner_range_m > outer_range_m) {
    fail_config(p + ".inner_range_m", inner_range_m, "must be <= outer_range_m");
  }
  if (completed_range_m < outer_range_m) {
    fail_config(p + ".completed_range_m", completed_range_m, "must be >= outer_range_m");
  }
  if (max_util_cpa_m <= min_util_cpa_m) {
    fail_config(p + ".max_util_cpa_m", max_util_cpa_m, "must be > min_util_cpa_m");
  }
  if (committed_time_s > horizon_s) {
    fail_config(p + ".committed_time_s", committed_time_s, "must be <= horizon_s");
  }
}

void OpRegionParams::validate(const std::string& p) const {
  check_fields(p, *this);
  if (!polygon.empty() && polygon.size() < 3) {
    fail_config(p + ".polygon", static_cast<double>(polygon.size()),
                "needs at least 3 vertices (or none)");
  }
  validate_points(p + ".polygon", polygon);
  if (!polygon.empty()) require_convex(polygon, p + ".polygon");
  if (!(recover_course_tolerance_deg >= 0.0 && recover_course_tolerance_deg < 90.0)) {
    fail_config(p + ".recover_course_tolerance_deg", recover_course_tolerance_deg,
                "must be in [0, 90)");
  }
}

void SafetyGuardParams::validate(const std::string& p) const {
  check_fields(p, *this);
  if (escape_distance_m > clear_distance_m) {
    fail_config(p + ".escape_distance_m", escape_distance_m, "must be <= clear_distance_m");
  }
  if (escape_range_m < clear_distance_m) {
    fail_config(p + ".escape_range_m", escape_range_m, "must be >= clear_distance_m");
  }
  if (step_s > horizon_s) fail_config(p + ".step_s", step_s, "must be <= horizon_s");
}

}  // namespace convoy::behaviours
