#include "convoy/report/maneuvers.h"

#include <gtest/gtest.h>

#include <cmath>

namespace convoy::report {
namespace {

TEST(SurgeStep, ReachesClosedFormTopSpeed) {
  const hull::HeronHull hull{hull::HeronParams{}};
  const SurgeStep s = surge_step(hull, 100.0, 0.02, 60.0);
  EXPECT_NEAR(s.top_speed_mps, hull.steady_surge_speed_mps(100.0), 1e-6);
  EXPECT_GT(s.time_to_90pct_s, 0.5);
  EXPECT_LT(s.time_to_90pct_s, 10.0);
  // The first sample at or past 90 % is the reported one.
  for (const Sample& row : s.samples) {
    if (row.t_s < s.time_to_90pct_s) {
      EXPECT_LT(row.u_mps, 0.9 * s.top_speed_mps);
    }
  }
}

TEST(TurningCircle, DiameterMatchesSpeedOverYawRate) {
  const hull::HeronHull hull{hull::HeronParams{}};
  const TurningCircle t = turning_circle(hull, 60.0, 0.5, 0.02, 180.0);
  ASSERT_GT(t.diameter_m, 0.0);
  EXPECT_GT(t.steady_yaw_rate_degps, 0.0);  // positive mix turns to starboard
  // In a steady turn the track radius is V / r.
  const double expected = 2.0 * t.steady_speed_mps / (t.steady_yaw_rate_degps * M_PI / 180.0);
  EXPECT_NEAR(t.diameter_m, expected, 0.02 * expected);
}

TEST(HeadingStep, PidReachesTheNewHeading) {
  const hull::HeronHull hull{hull::HeronParams{}};
  const HeadingStep h =
      heading_step(hull, frontseat::FrontseatParams{}, 1.2, 90.0, 2.0, 0.02, 60.0, 60.0);
  EXPECT_TRUE(h.settled);
  EXPECT_GT(h.rise_time_s, 0.0);
  EXPECT_LT(h.settling_time_s, 60.0);
  EXPECT_NEAR(h.samples.back().heading_deg, 90.0, 2.0);
  EXPECT_NEAR(h.samples.back().u_mps, 1.2, 0.1);  // the speed loop holds cruise speed
}

TEST(HeadingStep, NegativeStepTurnsToPort) {
  const hull::HeronHull hull{hull::HeronParams{}};
  const HeadingStep h =
      heading_step(hull, frontseat::FrontseatParams{}, 1.2, -90.0, 2.0, 0.02, 60.0, 60.0);
  EXPECT_TRUE(h.settled);
  EXPECT_NEAR(h.samples.back().heading_deg, 270.0, 2.0);
}

}  // namespace
}  // namespace convoy::report
