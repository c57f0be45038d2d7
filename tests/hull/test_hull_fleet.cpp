#include "convoy/hull/hull_fleet.h"

#include <gtest/gtest.h>

#include <cmath>

#include "convoy/common/validation.h"

namespace convoy::hull {
namespace {

TEST(HullFleet, StepsEveryHullIndependently) {
  HullFleet fleet(HeronParams{}, EnvironmentParams{}, IntegratorParams{});
  const std::size_t a = fleet.add_hull(0.0, 0.0, 0.0);
  const std::size_t b = fleet.add_hull(10.0, 5.0, 90.0);
  fleet.set_command(a, {60.0, 60.0});
  for (int i = 0; i < 500; ++i) fleet.step();
  EXPECT_NEAR(fleet.time_s(), 10.0, 1e-12);
  EXPECT_GT(fleet.state(a).y_m, 5.0);
  EXPECT_EQ(fleet.state(b).x_m, 10.0);  // no command: stays put
  EXPECT_EQ(fleet.state(b).y_m, 5.0);
  EXPECT_NEAR(fleet.kinematics(b).heading_deg, 90.0, 1e-12);

  // Same result as stepping the model alone.
  const HeronHull model{HeronParams{}};
  HullState s;
  for (int i = 0; i < 500; ++i) s = model.step(s, {60.0, 60.0}, EnvironmentSample{}, 0.02);
  EXPECT_EQ(s.y_m, fleet.state(a).y_m);
}

TEST(HullFleet, BadIndexAndBadParamsThrow) {
  HullFleet fleet(HeronParams{}, EnvironmentParams{}, IntegratorParams{});
  EXPECT_THROW(fleet.set_command(3, {}), std::out_of_range);
  IntegratorParams bad;
  bad.dt_s = -1.0;
  EXPECT_THROW(HullFleet(HeronParams{}, EnvironmentParams{}, bad), ConfigError);
  HeronParams bad_hull;
  bad_hull.mass_surge_kg = -1.0;
  EXPECT_THROW(HullFleet(bad_hull, EnvironmentParams{}, IntegratorParams{}), ConfigError);
}

}  // namespace
}  // namespace convoy::hull
