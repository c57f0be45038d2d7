#include "convoy/hull/heron_hull.h"

#include <algorithm>
#include <cmath>

#include "convoy/common/angles.h"

namespace convoy::hull {

namespace {

double sanitize_input(double pct, double lo) {
  if (!std::isfinite(pct)) return 0.0;
  return std::clamp(pct, lo, 100.0);
}

}  // namespace

StateVector to_vector(const HullState& s) {
  StateVector v;
  v << s.x_m, s.y_m, s.psi_rad, s.u_mps, s.v_mps, s.r_radps, s.zeta_left_pct, s.zeta_right_pct;
  return v;
}

HullState from_vector(const StateVector& v) {
  return HullState{v(0), v(1), v(2), v(3), v(4), v(5), v(6), v(7)};
}

HeronHull::HeronHull(const HeronParams& params)
    : params_(params),
      forward_{params.thrust_fwd_lin_n_per_pct, params.thrust_fwd_quad_n_per_pct2},
      reverse_{params.thrust_rev_lin_n_per_pct, params.thrust_rev_quad_n_per_pct2} {
  params_.validate();
}

ThrusterCommand HeronHull::clamp_command(const ThrusterCommand& command) const {
  const double lo = params_.allow_reverse ? -100.0 : 0.0;
  return ThrusterCommand{sanitize_input(command.left_pct, lo),
                         sanitize_input(command.right_pct, lo)};
}

Eigen::Vector3d HeronHull::thrust_forces(double zeta_left_pct, double zeta_right_pct) const {
  const double f_left =
      thruster_force_n(zeta_left_pct, forward_, reverse_, params_.thrust_force_limit_n);
  const double f_right =
      thruster_force_n(zeta_right_pct, forward_, reverse_, params_.thrust_force_limit_n);
  // Left thruster sits at y = -p (port): pushing forward it yaws the bow to starboard.
  return {f_left + f_right, 0.0, params_.thruster_offset_y_m * (f_left - f_right)};
}

StateVector HeronHull::derivative(const HullState& s, const ThrusterCommand& command,
                                  const EnvironmentSample& env) const {
  const HeronParams& p = params_;
  const double sin_psi = std::sin(s.psi_rad);
  const double cos_psi = std::cos(s.psi_rad);
  const double u = s.u_mps;
  const double v = s.v_mps;
  const double r = s.r_radps;

  Eigen::Vector3d tau = thrust_forces(s.zeta_left_pct, s.zeta_right_pct);

  if (env.wind_east_mps != 0.0 || env.wind_north_mps != 0.0) {
    // Air velocity relative to the hull (the hull moves over ground at R v + current).
    const double ground_east = u * sin_psi + v * cos_psi + env.current_east_mps;
    const double ground_north = u * cos_psi - v * sin_psi + env.current_north_mps;
    const double rel_east = env.wind_east_mps - ground_east;
    const double rel_north = env.wind_north_mps - ground_north;
    const double rel_u = rel_east * sin_psi + rel_north * cos_psi;
    const double rel_v = rel_east * cos_psi - rel_north * sin_psi;
    const double q = 0.5 * env.air_density_kg_m3;
    const double fx = q * p.wind_coeff_surge * p.wind_area_frontal_m2 * std::abs(rel_u) * rel_u;
    const double fy = q * p.wind_coeff_sway * p.wind_area_lateral_m2 * std::abs(rel_v) * rel_v;
    tau += Eigen::Vector3d(fx, fy, p.wind_center_of_pressure_x_m * fy);
  }

  const double m1 = p.mass_surge_kg;
  const double m2 = p.mass_sway_kg;
  // C(v) v with the paper's C: rows (-m2 v r, m1 u r, m2 v u - m1 u v + m1 u r).
  const double yaw_coriolis_damping = p.coriolis == CoriolisForm::kPaper ? m1 * std::abs(u) : 0.0;
  const Eigen::Vector3d coriolis(-m2 * v * r, m1 * u * r,
                                 (m2 - m1) * u * v + yaw_coriolis_damping * r);
  const Eigen::Vector3d damping(
      (p.damping_surge_lin_n_s_per_m + p.damping_surge_quad_n_s2_per_m2 * std::abs(u)) * u,
      (p.damping_sway_lin_n_s_per_m + p.damping_sway_quad_n_s2_per_m2 * std::abs(v)) * v,
      (p.damping_yaw_lin_n_m_s_per_rad + p.damping_yaw_quad_n_m_s2_per_rad2 * std::abs(r)) * r);
  const Eigen::Vector3d accel =
      (tau - coriolis - damping).cwiseQuotient(Eigen::Vector3d(m1, m2, p.inertia_yaw_kg_m2));

  const ThrusterCommand cmd = clamp_command(command);
  StateVector d;
  d << u * sin_psi + v * cos_psi + env.current_east_mps,
      u * cos_psi - v * sin_psi + env.current_north_mps, r, accel(0), accel(1), accel(2),
      (cmd.left_pct - s.zeta_left_pct) / p.thruster_lag_s,
      (cmd.right_pct - s.zeta_right_pct) / p.thruster_lag_s;
  return d;
}

HullState HeronHull::step(const HullState& state, const ThrusterCommand& command,
                          const EnvironmentSample& env, double dt_s) const {
  const StateVector x0 = to_vector(state);
  const StateVector k1 = derivative(state, command, env);
  const StateVector k2 = derivative(from_vector(x0 + 0.5 * dt_s * k1), command, env);
  const StateVector k3 = derivative(from_vector(x0 + 0.5 * dt_s * k2), command, env);
  const StateVector k4 = derivative(from_vector(x0 + dt_s * k3), command, env);
  HullState next = from_vector(x0 + (dt_s / 6.0) * (k1 + 2.0 * k2 + 2.0 * k3 + k4));
  next.psi_rad = std::fmod(next.psi_rad, 2.0 * kPi);
  if (next.psi_rad < 0.0) next.psi_rad += 2.0 * kPi;
  return next;
}

double HeronHull::steady_surge_speed_mps(double zeta_pct) const {
  const double z = sanitize_input(zeta_pct, params_.allow_reverse ? -100.0 : 0.0);
  const double thrust = thrust_forces(z, z)(0);
  // Solve b_q u|u| + b_l u = T for u (odd in u, so solve for |T| and restore the sign).
  const double bl = params_.damping_surge_lin_n_s_per_m;
  const double bq = params_.damping_surge_quad_n_s2_per_m2;
  const double t = std::abs(thrust);
  const double speed = bq > 0.0 ? (-bl + std::sqrt(bl * bl + 4.0 * bq * t)) / (2.0 * bq) : t / bl;
  return thrust < 0.0 ? -speed : speed;
}

HullKinematics HeronHull::kinematics(const HullState& s, const EnvironmentSample& env) const {
  const double sin_psi = std::sin(s.psi_rad);
  const double cos_psi = std::cos(s.psi_rad);
  const double east = s.u_mps * sin_psi + s.v_mps * cos_psi + env.current_east_mps;
  const double north = s.u_mps * cos_psi - s.v_mps * sin_psi + env.current_north_mps;
  HullKinematics k;
  k.heading_deg = wrap_deg_360(rad_to_deg(s.psi_rad));
  k.speed_over_ground_mps = std::hypot(east, north);
  k.course_over_ground_deg = bearing_deg(east, north);
  k.yaw_rate_degps = rad_to_deg(s.r_radps);
  return k;
}

}  // namespace convoy::hull
