#include "convoy/frontseat/crab_estimator.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

#include "convoy/common/angles.h"
#include "convoy/common/validation.h"

namespace convoy::frontseat {
namespace {

CrabParams on(double time_constant_s = 5.0) {
  CrabParams p;
  p.time_constant_s = time_constant_s;
  return p;
}

// A hull holding heading_deg at surge_mps while the wind sets it by (drift_east, drift_north):
// fixes every 0.1 s for duration_s, starting where `nav` is.
void drive(CrabEstimator& crab, NavState& nav, double heading_deg, double surge_mps,
           double drift_east_mps, double drift_north_mps, double duration_s,
           double yaw_rate_degps = 0.0) {
  const double rad = deg_to_rad(heading_deg);
  const double east = surge_mps * std::sin(rad) + drift_east_mps;
  const double north = surge_mps * std::cos(rad) + drift_north_mps;
  const int steps = static_cast<int>(std::lround(duration_s / 0.1));
  for (int i = 0; i < steps; ++i) {
    nav.x_m += east * 0.1;
    nav.y_m += north * 0.1;
    nav.stamp_s += 0.1;
    nav.heading_deg = heading_deg;
    nav.speed_mps = std::hypot(east, north);
    nav.yaw_rate_degps = yaw_rate_degps;
    crab.update(nav);
  }
}

double expected_crab_deg(double sway_mps, double speed_mps) {
  return rad_to_deg(std::atan2(sway_mps, speed_mps));
}

TEST(CrabEstimator, OffByDefaultWhateverTheDrift) {
  CrabEstimator crab{CrabParams{}};
  EXPECT_FALSE(crab.enabled());
  NavState nav;
  drive(crab, nav, 90.0, 1.2, 0.0, -0.3, 60.0);
  EXPECT_EQ(crab.crab_deg(90.0, 1.2), 0.0);
  EXPECT_EQ(crab.drift_north_mps(), 0.0);
}

TEST(CrabEstimator, NothingLearntMeansNoCrab) {
  CrabEstimator crab(on());
  EXPECT_EQ(crab.crab_deg(123.0, 1.2), 0.0);
}

// Heading east with the wind setting the hull south: the track lies to starboard of the bow.
// The drift is a world-frame vector, so the same estimate says what a westward leg will need
// (track to port) and that a leg along the drift needs no crab at all.
TEST(CrabEstimator, LearnsTheDriftOnOneLegAndCarriesItToTheOthers) {
  CrabEstimator crab(on(5.0));
  NavState nav;
  drive(crab, nav, 90.0, 1.2, 0.0, -0.3, 60.0);  // 12 time constants
  EXPECT_NEAR(crab.drift_north_mps(), -0.3, 1e-3);
  EXPECT_NEAR(crab.drift_east_mps(), 0.0, 1e-9);
  EXPECT_NEAR(crab.crab_deg(90.0, 1.2), expected_crab_deg(0.3, 1.2), 0.05);    // +14 deg
  EXPECT_NEAR(crab.crab_deg(270.0, 1.2), expected_crab_deg(-0.3, 1.2), 0.05);  // -14 deg
  EXPECT_NEAR(crab.crab_deg(180.0, 1.2), 0.0, 0.05);
  // The slower the hull, the more it must crab for the same drift.
  EXPECT_GT(crab.crab_deg(90.0, 0.6), crab.crab_deg(90.0, 1.2));
}

// One heading sees only the drift across it; a second leg at right angles supplies the other
// component, and the estimate then predicts an oblique course it never ran.
TEST(CrabEstimator, TwoHeadingsGiveTheWholeDriftVector) {
  CrabEstimator crab(on(5.0));
  NavState nav;
  drive(crab, nav, 0.0, 1.2, 0.2, -0.2, 60.0);
  EXPECT_NEAR(crab.drift_east_mps(), 0.2, 1e-3);
  EXPECT_NEAR(crab.drift_north_mps(), 0.0, 1e-3);  // along the bow: not seen yet
  drive(crab, nav, 90.0, 1.2, 0.2, -0.2, 60.0);
  EXPECT_NEAR(crab.drift_east_mps(), 0.2, 1e-3);
  EXPECT_NEAR(crab.drift_north_mps(), -0.2, 1e-3);
  // Course 45: starboard axis (0.707, -0.707), sway 0.283 m/s.
  EXPECT_NEAR(crab.crab_deg(45.0, 1.2), expected_crab_deg(0.2 * std::sqrt(2.0), 1.2), 0.1);
  EXPECT_NEAR(crab.crab_deg(135.0, 1.2), 0.0, 0.1);
}

TEST(CrabEstimator, FollowsTheFilterTimeConstant) {
  CrabEstimator crab(on(10.0));
  NavState nav;
  drive(crab, nav, 90.0, 1.2, 0.0, -0.3, 10.0);  // one time constant: 1 - 1/e of the way
  EXPECT_NEAR(crab.drift_north_mps(), -0.3 * (1.0 - std::exp(-1.0)), 0.01);
}

// A turning hull skids outwards; that is not drift and must not be learnt. Nor is anything
// learnt at a crawl, where the heading says little about the track.
TEST(CrabEstimator, LearnsNothingWhileTurningOrSlow) {
  CrabEstimator crab(on(5.0));
  NavState nav;
  drive(crab, nav, 90.0, 1.2, 0.0, -0.3, 30.0, /*yaw_rate_degps=*/6.0);
  EXPECT_EQ(crab.drift_north_mps(), 0.0);
  drive(crab, nav, 90.0, 0.2, 0.0, -0.1, 30.0);  // 0.22 m/s over ground < 0.4
  EXPECT_EQ(crab.drift_north_mps(), 0.0);
  drive(crab, nav, 90.0, 1.2, 0.0, -0.3, 30.0);
  EXPECT_NEAR(crab.drift_north_mps(), -0.3, 0.01);
  drive(crab, nav, 90.0, 1.2, 0.0, 0.3, 30.0, /*yaw_rate_degps=*/-6.0);  // held through a turn
  EXPECT_NEAR(crab.drift_north_mps(), -0.3, 0.01);
}

TEST(CrabEstimator, IgnoresGarbageStaleAndTinySteps) {
  CrabEstimator crab(on(5.0));
  NavState nav;
  drive(crab, nav, 90.0, 1.2, 0.0, -0.3, 30.0);
  const double learnt = crab.drift_north_mps();
  NavState bad = nav;
  bad.x_m = std::numeric_limits<double>::quiet_NaN();
  crab.update(bad);
  bad = nav;
  bad.heading_deg = std::numeric_limits<double>::infinity();
  crab.update(bad);
  NavState same_time = nav;
  same_time.y_m += 5.0;  // a jump with no time passing says nothing about velocity
  crab.update(same_time);
  EXPECT_EQ(crab.drift_north_mps(), learnt);
  // Fixes 1 cm apart are skipped, but the base stays: the next real step spans them all.
  NavState creep = nav;
  for (int i = 0; i < 5; ++i) {
    creep.stamp_s += 0.1;
    creep.y_m += 0.001;
    crab.update(creep);
  }
  EXPECT_EQ(crab.drift_north_mps(), learnt);
  EXPECT_EQ(crab.crab_deg(std::numeric_limits<double>::quiet_NaN(), 1.2), 0.0);
}

TEST(CrabEstimator, CrabAndDriftAreCapped) {
  CrabParams p = on(1.0);
  p.max_crab_deg = 20.0;
  p.max_drift_mps = 0.5;
  CrabEstimator crab(p);
  NavState nav;
  drive(crab, nav, 90.0, 1.2, 0.0, -2.0, 30.0);  // a hull swept sideways at 2 m/s
  EXPECT_NEAR(std::hypot(crab.drift_east_mps(), crab.drift_north_mps()), 0.5, 1e-9);
  EXPECT_DOUBLE_EQ(crab.crab_deg(90.0, 1.2), 20.0);
  EXPECT_DOUBLE_EQ(crab.crab_deg(270.0, 1.2), -20.0);
}

// Calm water: the skid out of slow turns leaves a few hundredths of a m/s in the estimate,
// which must not steer the hull. Between min_drift_mps and full_drift_mps the crab ramps in.
TEST(CrabEstimator, ASmallDriftIsNotAllowedForAndALargerOneRampsIn) {
  const auto crab_after = [](double drift_mps) {
    CrabEstimator crab(on(5.0));
    NavState nav;
    drive(crab, nav, 90.0, 1.2, 0.0, -drift_mps, 60.0);
    return crab.crab_deg(90.0, 1.2);
  };
  EXPECT_EQ(crab_after(0.07), 0.0);  // under min_drift_mps (0.1)
  EXPECT_NEAR(crab_after(0.125), 0.5 * expected_crab_deg(0.125, 1.2), 0.05);  // half way
  EXPECT_NEAR(crab_after(0.2), expected_crab_deg(0.2, 1.2), 0.05);            // over full_drift_mps
}

TEST(CrabEstimator, RejectsBadParameters) {
  CrabParams p = on();
  p.time_constant_s = -1.0;
  try {
    CrabEstimator crab(p);
    FAIL() << "accepted a negative time constant";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("frontseat.crab.time_constant_s"), std::string::npos)
        << e.what();
  }
  p = on();
  p.min_speed_mps = 0.0;
  EXPECT_THROW(CrabEstimator{p}, ConfigError);
  p = on();
  p.max_crab_deg = 75.0;
  EXPECT_THROW(CrabEstimator{p}, ConfigError);
  p = on();
  p.full_drift_mps = p.min_drift_mps;
  try {
    CrabEstimator crab(p);
    FAIL() << "accepted an empty ramp";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("frontseat.crab.full_drift_mps"), std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace convoy::frontseat
