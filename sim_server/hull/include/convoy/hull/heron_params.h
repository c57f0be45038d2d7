#pragma once
// Parameters of the 3-DoF Heron M300 hull model (paper Eq. 7-11), with where each one comes
// from. Units are in the names. validate() is the one place the values are checked.
//
// Sources: [desc] Clearpath Heron URDF/Gazebo description; [vendor] Clearpath spec sheet;
// [authors] the paper authors' path predictor; [fit] least squares on [desc]'s force table
// (see thrust_model.h and docs/hull-model.md); [cal] calibrated here, see below.

namespace convoy::hull {

/// The off-diagonal Coriolis terms of the paper's C(v) are the usual rigid-body ones. The paper
/// prints an extra m1*u in the (3,3) entry, which acts as yaw damping growing with surge speed.
enum class CoriolisForm {
  kPaper,          ///< C as printed in the paper, with m1*|u| at (3,3) so it never adds energy.
  kSkewSymmetric,  ///< The textbook rigid-body form, (3,3) = 0.
};

struct HeronParams {
  // Inertia H = diag(m1, m2, I_z).
  double mass_surge_kg = 38.0;      ///< m1: 28 kg hull + 10 kg payload [desc]; no added mass known.
  double mass_sway_kg = 38.0;       ///< m2: as m1.
  double inertia_yaw_kg_m2 = 30.0;  ///< I_z: [authors] (the description's 10 is a placeholder).

  // Linear damping D_L and quadratic damping D_q (Eq. 9). Surge values are [desc]'s 16.45 and
  // 2.942 scaled by 1.8 [cal] so that full thrust gives 1.79 m/s (vendor: about 1.7 m/s; the
  // helm's maximum 2.0 m/s). With [desc]'s values unscaled the top speed would be 2.75 m/s.
  double damping_surge_lin_n_s_per_m = 29.61;
  double damping_sway_lin_n_s_per_m = 15.80;       ///< [desc]
  double damping_yaw_lin_n_m_s_per_rad = 6.0;      ///< [desc]
  double damping_surge_quad_n_s2_per_m2 = 5.2956;  ///< [desc] 2.942 x 1.8 [cal]
  double damping_sway_quad_n_s2_per_m2 = 2.762;    ///< [desc]
  double damping_yaw_quad_n_m_s2_per_rad2 = 5.0;   ///< [desc]

  CoriolisForm coriolis = CoriolisForm::kPaper;

  // Thrusters (Eq. 11). Forward curve F = lin*z + quad*z^2 fitted to [desc]'s table on
  // z = 0..100 % [fit]; reverse curve fitted the same way to the table's negative half.
  double thrust_fwd_lin_n_per_pct = 0.24050435;
  double thrust_fwd_quad_n_per_pct2 = 0.00111739;
  double thrust_rev_lin_n_per_pct = 0.14253913;
  double thrust_rev_quad_n_per_pct2 = 0.00065652;
  double thrust_force_limit_n = 35.0;   ///< per thruster [desc]
  double thruster_lag_s = 0.05;         ///< first-order actuator time constant [desc]
  double thruster_offset_y_m = 0.3777;  ///< moment arm p: thrusters at y = +-0.3777 m [desc]
  /// The M300 takes -100..100 [paper]; im300's default mixer never sends a negative input,
  /// only a frontseat pivot does.
  bool allow_reverse = true;

  // Wind loading (only used when the environment has wind). Areas from [desc]'s 1.35 x 1.0 m
  // footprint with about 0.3 m of hull and payload above the water; coefficients are typical
  // bluff-body values.
  double wind_area_frontal_m2 = 0.30;
  double wind_area_lateral_m2 = 0.45;
  double wind_coeff_surge = 0.8;
  double wind_coeff_sway = 1.0;
  double wind_center_of_pressure_x_m =
      0.10;  ///< ahead of the centre of mass: the bow falls off downwind

  /// Throws convoy::ConfigError naming the key and value of the first bad field.
  void validate() const;
};

/// Parameters of the integrator.
struct IntegratorParams {
  double dt_s = 0.02;  ///< fixed RK4 step; stable for dt well below the thruster lag x 2.7.
  void validate() const;
};

}  // namespace convoy::hull
