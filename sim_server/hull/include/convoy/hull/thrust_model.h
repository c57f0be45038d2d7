#pragma once
// Heron M300 thrust model (paper Eq. 11).
//
// Each thruster's force is quadratic in its input zeta in percent:
//   F(zeta) = theta_lin * zeta + theta_quad * zeta^2      for zeta in [0, 100]
// clipped to the thruster's force limit. Surge force is F_L + F_R and the yaw moment is
// p * (F_L - F_R) (left thruster pushing turns the bow to starboard). The paper's
// theta_a1..theta_a4 are (theta_lin, theta_quad) of the left and of the right thruster.
//
// The coefficients are not published; fit_thrust_curve() obtains them by least squares from
// the force table of the Heron Gazebo description (convoy-facts section 6).

#include <span>

namespace convoy::hull {

/// Quadratic thruster curve through the origin: F = lin * zeta + quad * zeta^2 (N, zeta in %).
struct ThrustCurve {
  double lin_n_per_pct = 0.0;
  double quad_n_per_pct2 = 0.0;
};

/// Least-squares fit of F = lin*z + quad*z^2 to the samples (z_i, F_i). Throws
/// std::invalid_argument when the sizes differ, fewer than two samples are given, or the
/// samples do not determine both coefficients.
ThrustCurve fit_thrust_curve(std::span<const double> zeta_pct, std::span<const double> force_n);

/// Forward half of the Heron description's force table: inputs 0, 20, ..., 100 % and forces.
inline constexpr double kHeronForwardZetaPct[] = {0.0, 20.0, 40.0, 60.0, 80.0, 100.0};
inline constexpr double kHeronForwardForceN[] = {0.0, 2.24, 9.52, 21.28, 28.0, 33.6};
/// Reverse half, as magnitudes: inputs -0, -20, ..., -100 % give forces -0, -1.4, ..., -19.88 N.
inline constexpr double kHeronReverseForceN[] = {0.0, 1.4, 5.6, 12.6, 16.52, 19.88};

/// Force of one thruster (N) for input zeta_pct, using the forward curve for zeta >= 0 and the
/// reverse curve (on |zeta|, negated) below zero; clipped to [-limit, +limit].
double thruster_force_n(double zeta_pct, const ThrustCurve& forward, const ThrustCurve& reverse,
                        double force_limit_n);

}  // namespace convoy::hull
