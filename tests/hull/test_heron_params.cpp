#include "convoy/hull/heron_params.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <string>
#include <vector>

#include "convoy/common/validation.h"

namespace convoy::hull {
namespace {

struct Case {
  std::string key;
  std::function<void(HeronParams&)> corrupt;
  std::string value;
};

TEST(HeronParams, DefaultsAreValid) {
  EXPECT_NO_THROW(HeronParams{}.validate());
}

TEST(HeronParams, EveryBadFieldThrowsNamingKeyAndValue) {
  const std::vector<Case> cases = {
      {"hull.mass_surge_kg", [](HeronParams& p) { p.mass_surge_kg = -3.0; }, "-3"},
      {"hull.mass_sway_kg", [](HeronParams& p) { p.mass_sway_kg = 0.0; }, "0"},
      {"hull.inertia_yaw_kg_m2", [](HeronParams& p) { p.inertia_yaw_kg_m2 = NAN; }, "nan"},
      {"hull.damping_surge_lin_n_s_per_m",
       [](HeronParams& p) { p.damping_surge_lin_n_s_per_m = -1.0; }, "-1"},
      {"hull.damping_sway_lin_n_s_per_m",
       [](HeronParams& p) { p.damping_sway_lin_n_s_per_m = -2.0; }, "-2"},
      {"hull.damping_yaw_lin_n_m_s_per_rad",
       [](HeronParams& p) { p.damping_yaw_lin_n_m_s_per_rad = INFINITY; }, "inf"},
      {"hull.damping_surge_quad_n_s2_per_m2",
       [](HeronParams& p) { p.damping_surge_quad_n_s2_per_m2 = -0.5; }, "-0.5"},
      {"hull.damping_sway_quad_n_s2_per_m2",
       [](HeronParams& p) { p.damping_sway_quad_n_s2_per_m2 = -0.5; }, "-0.5"},
      {"hull.damping_yaw_quad_n_m_s2_per_rad2",
       [](HeronParams& p) { p.damping_yaw_quad_n_m_s2_per_rad2 = -0.5; }, "-0.5"},
      {"hull.damping_surge_lin_n_s_per_m",
       [](HeronParams& p) {
         p.damping_surge_lin_n_s_per_m = 0.0;
         p.damping_surge_quad_n_s2_per_m2 = 0.0;
       },
       "0"},
      {"hull.thrust_fwd_lin_n_per_pct", [](HeronParams& p) { p.thrust_fwd_lin_n_per_pct = NAN; },
       "nan"},
      {"hull.thrust_fwd_quad_n_per_pct2",
       [](HeronParams& p) { p.thrust_fwd_quad_n_per_pct2 = INFINITY; }, "inf"},
      {"hull.thrust_rev_lin_n_per_pct", [](HeronParams& p) { p.thrust_rev_lin_n_per_pct = NAN; },
       "nan"},
      {"hull.thrust_rev_quad_n_per_pct2",
       [](HeronParams& p) { p.thrust_rev_quad_n_per_pct2 = NAN; }, "nan"},
      {"hull.thrust_force_limit_n", [](HeronParams& p) { p.thrust_force_limit_n = 0.0; }, "0"},
      {"hull.thruster_lag_s", [](HeronParams& p) { p.thruster_lag_s = -0.05; }, "-0.05"},
      {"hull.thruster_offset_y_m", [](HeronParams& p) { p.thruster_offset_y_m = 0.0; }, "0"},
      {"hull.wind_area_frontal_m2", [](HeronParams& p) { p.wind_area_frontal_m2 = -1.0; }, "-1"},
      {"hull.wind_area_lateral_m2", [](HeronParams& p) { p.wind_area_lateral_m2 = -1.0; }, "-1"},
      {"hull.wind_coeff_surge", [](HeronParams& p) { p.wind_coeff_surge = -1.0; }, "-1"},
      {"hull.wind_coeff_sway", [](HeronParams& p) { p.wind_coeff_sway = NAN; }, "nan"},
      {"hull.wind_center_of_pressure_x_m",
       [](HeronParams& p) { p.wind_center_of_pressure_x_m = NAN; }, "nan"},
  };
  for (const Case& c : cases) {
    HeronParams p;
    c.corrupt(p);
    try {
      p.validate();
      ADD_FAILURE() << c.key << " did not throw";
    } catch (const ConfigError& e) {
      const std::string msg = e.what();
      EXPECT_EQ(msg.rfind(c.key + " = " + c.value + ":", 0), 0u) << msg;
    }
  }
}

TEST(IntegratorParams, BadStepThrows) {
  for (double dt : {0.0, -0.01, double(NAN), 1.0}) {
    IntegratorParams p;
    p.dt_s = dt;
    try {
      p.validate();
      ADD_FAILURE() << "dt " << dt << " did not throw";
    } catch (const ConfigError& e) {
      EXPECT_NE(std::string(e.what()).find("integrator.dt_s = "), std::string::npos);
    }
  }
  EXPECT_NO_THROW(IntegratorParams{}.validate());
}

}  // namespace
}  // namespace convoy::hull
