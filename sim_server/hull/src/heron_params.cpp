#include "convoy/hull/heron_params.h"

#include "convoy/common/validation.h"

namespace convoy::hull {

void HeronParams::validate() const {
  require_positive("hull.mass_surge_kg", mass_surge_kg);
  require_positive("hull.mass_sway_kg", mass_sway_kg);
  require_positive("hull.inertia_yaw_kg_m2", inertia_yaw_kg_m2);
  require_non_negative("hull.damping_surge_lin_n_s_per_m", damping_surge_lin_n_s_per_m);
  require_non_negative("hull.damping_sway_lin_n_s_per_m", damping_sway_lin_n_s_per_m);
  require_non_negative("hull.damping_yaw_lin_n_m_s_per_rad", damping_yaw_lin_n_m_s_per_rad);
  require_non_negative("hull.damping_surge_quad_n_s2_per_m2", damping_surge_quad_n_s2_per_m2);
  require_non_negative("hull.damping_sway_quad_n_s2_per_m2", damping_sway_quad_n_s2_per_m2);
  require_non_negative("hull.damping_yaw_quad_n_m_s2_per_rad2", damping_yaw_quad_n_m_s2_per_rad2);
  // A hull with no surge damping at all would accelerate without bound under thrust.
  if (damping_surge_lin_n_s_per_m + damping_surge_quad_n_s2_per_m2 <= 0.0) {
    fail_config("hull.damping_surge_lin_n_s_per_m", damping_surge_lin_n_s_per_m,
                "surge needs linear or quadratic damping > 0");
  }
  require_finite("hull.thrust_fwd_lin_n_per_pct", thrust_fwd_lin_n_per_pct);
  require_finite("hull.thrust_fwd_quad_n_per_pct2", thrust_fwd_quad_n_per_pct2);
  require_finite("hull.thrust_rev_lin_n_per_pct", thrust_rev_lin_n_per_pct);
  require_finite("hull.thrust_rev_quad_n_per_pct2", thrust_rev_quad_n_per_pct2);
  require_positive("hull.thrust_force_limit_n", thrust_force_limit_n);
  require_positive("hull.thruster_lag_s", thruster_lag_s);
  require_positive("hull.thruster_offset_y_m", thruster_offset_y_m);
  require_non_negative("hull.wind_area_frontal_m2", wind_area_frontal_m2);
  require_non_negative("hull.wind_area_lateral_m2", wind_area_lateral_m2);
  require_non_negative("hull.wind_coeff_surge", wind_coeff_surge);
  require_non_negative("hull.wind_coeff_sway", wind_coeff_sway);
  require_finite("hull.wind_center_of_pressure_x_m", wind_center_of_pressure_x_m);
}

void IntegratorParams::validate() const {
  require_positive("integrator.dt_s", dt_s);
  if (dt_s > 0.5) fail_config("integrator.dt_s", dt_s, "must be <= 0.5 s");
}

}  // namespace convoy::hull
