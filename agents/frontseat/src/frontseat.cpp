#include "convoy/frontseat/frontseat.h"

#include <algorithm>
#include <cmath>

#include "convoy/common/angles.h"
#include "convoy/common/validation.h"

namespace convoy::frontseat {

const char* to_string(SpeedMode mode) {
  switch (mode) {
    case SpeedMode::kIncrementalPid: return "incremental_pid";
    case SpeedMode::kSpeedFactor: return "speed_factor";
  }
  return "unknown";
}

bool from_string(std::string_view text, SpeedMode& out) {
  for (SpeedMode m : {SpeedMode::kIncrementalPid, SpeedMode::kSpeedFactor}) {
    if (text == to_string(m)) {
      out = m;
      return true;
    }
  }
  return false;
}

void FrontseatParams::validate() const {
  check_fields("frontseat", *this);
  if (control_period_s >= stale_timeout_s) {
    fail_config("frontseat.control_period_s", control_period_s,
                "must be shorter than frontseat.stale_timeout_s");
  }
}

Frontseat::Frontseat(const FrontseatParams& params)
    : params_(params),
      heading_pid_(params.heading_pid),
      speed_pid_(params.speed_pid),
      crab_(params.crab) {
  params_.validate();
}

void Frontseat::set_helm(double desired_heading_deg, double desired_speed_mps, double stamp_s) {
  if (!std::isfinite(desired_heading_deg) || !std::isfinite(desired_speed_mps) ||
      !std::isfinite(stamp_s)) {
    return;  // never act on garbage; the previous input goes stale instead
  }
  have_helm_ = true;
  desired_heading_deg_ = desired_heading_deg;
  desired_speed_mps_ = desired_speed_mps;
  helm_stamp_s_ = stamp_s;
}

void Frontseat::set_nav(double heading_deg, double speed_mps, double stamp_s) {
  if (!std::isfinite(heading_deg) || !std::isfinite(speed_mps) || !std::isfinite(stamp_s)) return;
  heading_unwrapped_deg_ =
      have_nav_ ? heading_unwrapped_deg_ + wrap_deg_180(heading_deg - heading_deg_) : heading_deg;
  have_nav_ = true;
  heading_deg_ = heading_deg;
  speed_mps_ = speed_mps;
  nav_stamp_s_ = stamp_s;
}

void Frontseat::set_nav(const NavState& nav) {
  crab_.update(nav);
  set_nav(nav.heading_deg, nav.speed_mps, nav.stamp_s);
}

FrontseatOutput Frontseat::stop(FrontseatStatus status) {
  thrust_pct_ = 0.0;
  heading_pid_.reset();
  speed_pid_.reset();
  FrontseatOutput out;
  out.status = status;
  return out;
}

FrontseatOutput Frontseat::update(double now_s) {
  if (!have_helm_) return stop(FrontseatStatus::kNoHelm);
  if (!have_nav_) return stop(FrontseatStatus::kNoNav);
  if (now_s - helm_stamp_s_ > params_.stale_timeout_s) return stop(FrontseatStatus::kStaleHelm);
  if (now_s - nav_stamp_s_ > params_.stale_timeout_s) return stop(FrontseatStatus::kStaleNav);
  const double crab_deg = crab_.crab_deg(desired_heading_deg_, speed_mps_);
  const double heading_error_deg = wrap_deg_180(desired_heading_deg_ - crab_deg - heading_deg_);
  if (pivot_ && params_.pivot_reverse_pct > 0.0 &&
      std::abs(heading_error_deg) > params_.pivot_done_deg) {
    FrontseatOutput out = stop(FrontseatStatus::kActive);  // the loops start afresh after it
    out.mix = heading_error_deg > 0.0 ? 1.0 : -1.0;
    // The port (left) thruster ahead turns the bow to starboard.
    out.thrusters = heading_error_deg > 0.0
                        ? ThrusterPair{params_.pivot_forward_pct, -params_.pivot_reverse_pct}
                        : ThrusterPair{-params_.pivot_reverse_pct, params_.pivot_forward_pct};
    return out;
  }
  if (desired_speed_mps_ < params_.min_speed_mps) return stop(FrontseatStatus::kZeroSpeed);

  double thrust = 0.0;
  if (params_.speed_mode == SpeedMode::kSpeedFactor) {
    thrust = desired_speed_mps_ * params_.speed_factor_pct_per_mps;
  } else {
    thrust = thrust_pct_ + speed_pid_.run(desired_speed_mps_ - speed_mps_, now_s);
    if (brake_ && (params_.brake_base_pct > 0.0 || params_.brake_pct_per_mps > 0.0)) {
      thrust =
          std::min(thrust, params_.brake_base_pct + params_.brake_pct_per_mps * desired_speed_mps_);
    }
  }
  thrust_pct_ = std::clamp(thrust, 0.0, params_.max_thrust_pct);

  FrontseatOutput out;
  out.status = FrontseatStatus::kActive;
  out.thrust_pct = thrust_pct_;
  if (thrust_pct_ > 0.0) {
    const double error = heading_error_deg;
    const double pid = params_.heading_derivative_on_measurement
                           ? heading_pid_.run(error, now_s, -heading_unwrapped_deg_)
                           : heading_pid_.run(error, now_s);
    out.rudder_deg = std::clamp(pid, -params_.max_rudder_deg, params_.max_rudder_deg);
    out.mix = std::clamp(out.rudder_deg / params_.full_mix_rudder_deg, -1.0, 1.0);
  }
  out.thrusters = mix_thrust(out.thrust_pct, out.mix);
  out.crab_deg = crab_deg;
  return out;
}

const char* to_string(FrontseatStatus status) {
  switch (status) {
    case FrontseatStatus::kActive: return "active";
    case FrontseatStatus::kNoHelm: return "no_helm";
    case FrontseatStatus::kNoNav: return "no_nav";
    case FrontseatStatus::kStaleHelm: return "stale_helm";
    case FrontseatStatus::kStaleNav: return "stale_nav";
    case FrontseatStatus::kZeroSpeed: return "zero_speed";
  }
  return "unknown";
}

}  // namespace convoy::frontseat
