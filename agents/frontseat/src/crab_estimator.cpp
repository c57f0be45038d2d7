#include "convoy/frontseat/crab_estimator.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "convoy/common/angles.h"
#include "convoy/common/validation.h"

namespace convoy::frontseat {
namespace {

// The starboard axis of a compass heading, (east, north).
void starboard_axis(double heading_deg, double& east, double& north) {
  const double rad = deg_to_rad(heading_deg);
  east = std::cos(rad);
  north = -std::sin(rad);
}

}  // namespace

void CrabParams::validate(const char* prefix) const {
  check_fields(prefix, *this);
  if (!(full_drift_mps > min_drift_mps)) {
    fail_config(std::string(prefix) + ".full_drift_mps", full_drift_mps,
                "must be above " + std::string(prefix) + ".min_drift_mps");
  }
}

CrabEstimator::CrabEstimator(const CrabParams& params) : params_(params) {
  params_.validate("frontseat.crab");
}

void CrabEstimator::update(const NavState& nav) {
  if (!enabled()) return;
  if (!std::isfinite(nav.x_m) || !std::isfinite(nav.y_m) || !std::isfinite(nav.heading_deg) ||
      !std::isfinite(nav.speed_mps) || !std::isfinite(nav.yaw_rate_degps) ||
      !std::isfinite(nav.stamp_s)) {
    return;
  }
  if (!have_fix_) {
    have_fix_ = true;
    last_ = nav;
    return;
  }
  const double dt_s = nav.stamp_s - last_.stamp_s;
  if (!(dt_s > 0.0)) return;
  const double dx_m = nav.x_m - last_.x_m;
  const double dy_m = nav.y_m - last_.y_m;
  if (std::hypot(dx_m, dy_m) < params_.min_step_m) return;  // keep the older fix as the base
  const NavState from = last_;
  last_ = nav;
  // The gyro's rate, and the step's own heading change (a jump the gyro missed; 1 deg of it
  // allowed for compass jitter).
  const double turned_deg = std::abs(wrap_deg_180(nav.heading_deg - from.heading_deg));
  if (nav.speed_mps < params_.min_speed_mps ||
      std::abs(nav.yaw_rate_degps) > params_.max_yaw_rate_degps ||
      turned_deg > std::max(1.0, params_.max_yaw_rate_degps * dt_s)) {
    return;
  }
  double s_east = 0.0;
  double s_north = 0.0;
  starboard_axis(from.heading_deg + 0.5 * wrap_deg_180(nav.heading_deg - from.heading_deg), s_east,
                 s_north);
  const double sway_mps = (dx_m * s_east + dy_m * s_north) / dt_s;
  const double error_mps = sway_mps - (drift_east_mps_ * s_east + drift_north_mps_ * s_north);
  const double gain = std::min(1.0, dt_s / params_.time_constant_s);
  drift_east_mps_ += gain * error_mps * s_east;
  drift_north_mps_ += gain * error_mps * s_north;
  const double drift_mps = std::hypot(drift_east_mps_, drift_north_mps_);
  if (drift_mps > params_.max_drift_mps) {
    drift_east_mps_ *= params_.max_drift_mps / drift_mps;
    drift_north_mps_ *= params_.max_drift_mps / drift_mps;
  }
}

double CrabEstimator::crab_deg(double course_deg, double speed_mps) const {
  if (!enabled() || !std::isfinite(course_deg) || !std::isfinite(speed_mps)) return 0.0;
  double s_east = 0.0;
  double s_north = 0.0;
  starboard_axis(course_deg, s_east, s_north);
  const double drift_mps = std::hypot(drift_east_mps_, drift_north_mps_);
  const double engaged = std::clamp(
      (drift_mps - params_.min_drift_mps) / (params_.full_drift_mps - params_.min_drift_mps), 0.0,
      1.0);
  const double sway_mps = engaged * (drift_east_mps_ * s_east + drift_north_mps_ * s_north);
  const double crab = rad_to_deg(std::atan2(sway_mps, std::max(speed_mps, params_.min_speed_mps)));
  return std::clamp(crab, -params_.max_crab_deg, params_.max_crab_deg);
}

}  // namespace convoy::frontseat
