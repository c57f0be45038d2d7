#include "convoy/report/maneuvers.h"

#include <algorithm>
#include <cmath>

#include "convoy/common/angles.h"

namespace convoy::report {

namespace {

const hull::EnvironmentSample kCalm{};

Sample sample_of(double t_s, const hull::HullState& s, double desired_heading_deg) {
  return Sample{t_s,
                s.x_m,
                s.y_m,
                wrap_deg_360(rad_to_deg(s.psi_rad)),
                s.u_mps,
                s.v_mps,
                rad_to_deg(s.r_radps),
                s.zeta_left_pct,
                s.zeta_right_pct,
                desired_heading_deg};
}

int step_count(double duration_s, double dt_s) {
  return static_cast<int>(std::lround(duration_s / dt_s));
}

}  // namespace

SurgeStep surge_step(const hull::HeronHull& hull, double zeta_pct, double dt_s, double duration_s) {
  SurgeStep out;
  hull::HullState s;
  const int steps = step_count(duration_s, dt_s);
  out.samples.push_back(sample_of(0.0, s, 0.0));
  for (int i = 1; i <= steps; ++i) {
    s = hull.step(s, {zeta_pct, zeta_pct}, kCalm, dt_s);
    out.samples.push_back(sample_of(i * dt_s, s, 0.0));
  }
  out.top_speed_mps = s.u_mps;
  for (const Sample& row : out.samples) {
    if (row.u_mps >= 0.9 * out.top_speed_mps) {
      out.time_to_90pct_s = row.t_s;
      break;
    }
  }
  return out;
}

TurningCircle turning_circle(const hull::HeronHull& hull, double thrust_pct, double mix,
                             double dt_s, double duration_s) {
  TurningCircle out;
  const frontseat::ThrusterPair cmd = frontseat::mix_thrust(thrust_pct, mix);
  hull::HullState s;
  const int steps = step_count(duration_s, dt_s);
  out.samples.push_back(sample_of(0.0, s, 0.0));
  for (int i = 1; i <= steps; ++i) {
    s = hull.step(s, {cmd.left_pct, cmd.right_pct}, kCalm, dt_s);
    out.samples.push_back(sample_of(i * dt_s, s, 0.0));
  }
  out.steady_yaw_rate_degps = rad_to_deg(s.r_radps);
  out.steady_speed_mps = hull.kinematics(s, kCalm).speed_over_ground_mps;
  // The last full revolution: walk back until the accumulated heading change reaches 360 deg.
  double turned_deg = 0.0;
  double min_x = s.x_m, max_x = s.x_m, min_y = s.y_m, max_y = s.y_m;
  for (std::size_t i = out.samples.size() - 1; i > 0 && turned_deg < 360.0; --i) {
    const Sample& a = out.samples[i];
    const Sample& b = out.samples[i - 1];
    turned_deg += std::abs(wrap_deg_180(a.heading_deg - b.heading_deg));
    min_x = std::min(min_x, b.x_m);
    max_x = std::max(max_x, b.x_m);
    min_y = std::min(min_y, b.y_m);
    max_y = std::max(max_y, b.y_m);
  }
  out.diameter_m = turned_deg >= 360.0 ? 0.5 * ((max_x - min_x) + (max_y - min_y)) : 0.0;
  return out;
}

HeadingStep heading_step(const hull::HeronHull& hull, const frontseat::FrontseatParams& params,
                         double speed_mps, double step_deg, double band_deg, double dt_s,
                         double warmup_s, double duration_s) {
  HeadingStep out;
  out.step_deg = step_deg;
  out.band_deg = band_deg;
  frontseat::Frontseat fs(params);
  hull::HullState s;
  frontseat::ThrusterPair cmd;
  const int steps = step_count(warmup_s + duration_s, dt_s);
  const int control_every = std::max(1, step_count(params.control_period_s, dt_s));
  const double target_deg = wrap_deg_360(step_deg);
  for (int i = 0; i <= steps; ++i) {
    const double t = i * dt_s;
    const bool stepped = t >= warmup_s;
    const double desired = stepped ? target_deg : 0.0;
    if (i % control_every == 0) {
      const hull::HullKinematics k = hull.kinematics(s, kCalm);
      fs.set_nav(k.heading_deg, k.speed_over_ground_mps, t);
      fs.set_helm(desired, speed_mps, t);
      cmd = fs.update(t).thrusters;
    }
    if (stepped) out.samples.push_back(sample_of(t - warmup_s, s, desired));
    s = hull.step(s, {cmd.left_pct, cmd.right_pct}, kCalm, dt_s);
  }
  // Progress along the step, in the step's direction: 0 at the start, step_deg at the target.
  const double sign = step_deg >= 0.0 ? 1.0 : -1.0;
  const double magnitude = std::abs(step_deg);
  double t10 = -1.0, t90 = -1.0, max_progress = 0.0, last_outside = 0.0;
  for (const Sample& row : out.samples) {
    const double error = wrap_deg_180(target_deg - row.heading_deg);
    const double progress = magnitude - sign * error;
    if (t10 < 0.0 && progress >= 0.1 * magnitude) t10 = row.t_s;
    if (t90 < 0.0 && progress >= 0.9 * magnitude) t90 = row.t_s;
    max_progress = std::max(max_progress, progress);
    if (std::abs(error) > band_deg) last_outside = row.t_s;
  }
  out.overshoot_deg = std::max(0.0, max_progress - magnitude);
  out.rise_time_s = (t10 >= 0.0 && t90 >= 0.0) ? t90 - t10 : 0.0;
  out.settled = !out.samples.empty() && last_outside < out.samples.back().t_s;
  out.settling_time_s = out.settled ? last_outside : duration_s;
  return out;
}

}  // namespace convoy::report
