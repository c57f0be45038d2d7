#include "convoy/frontseat/frontseat.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "convoy/common/angles.h"
#include "convoy/common/nav_state.h"
#include "convoy/common/validation.h"

namespace convoy::frontseat {
namespace {

FrontseatParams factor_mode() {
  FrontseatParams p;
  p.speed_mode = SpeedMode::kSpeedFactor;
  p.speed_factor_pct_per_mps = 40.0;
  return p;
}

TEST(Frontseat, AngleWrapAt359And1) {
  Frontseat fs(factor_mode());
  fs.set_nav(359.0, 1.0, 0.0);
  fs.set_helm(1.0, 1.0, 0.0);
  FrontseatOutput out = fs.update(0.0);
  EXPECT_DOUBLE_EQ(out.rudder_deg, 0.9 * 2.0);                 // +2 deg, not -358
  EXPECT_GT(out.thrusters.left_pct, out.thrusters.right_pct);  // turn to starboard

  Frontseat fs2(factor_mode());
  fs2.set_nav(1.0, 1.0, 0.0);
  fs2.set_helm(359.0, 1.0, 0.0);
  out = fs2.update(0.0);
  EXPECT_DOUBLE_EQ(out.rudder_deg, -0.9 * 2.0);
  EXPECT_LT(out.thrusters.left_pct, out.thrusters.right_pct);
}

TEST(Frontseat, AngleWrapAtPlusMinus180) {
  Frontseat fs(factor_mode());
  fs.set_nav(0.0, 1.0, 0.0);
  fs.set_helm(180.0, 1.0, 0.0);
  EXPECT_DOUBLE_EQ(fs.update(0.0).rudder_deg, 100.0);  // (-180, 180]: +180, then the clip
  Frontseat fs2(factor_mode());
  fs2.set_nav(90.0, 1.0, 0.0);
  fs2.set_helm(-90.0, 1.0, 0.0);  // -90 - 90 = -180 -> +180
  EXPECT_DOUBLE_EQ(fs2.update(0.0).rudder_deg, 100.0);
}

TEST(Frontseat, DerivativeOnMeasurementHasNoSetpointKick) {
  FrontseatParams p = factor_mode();
  p.heading_derivative_on_measurement = true;
  p.heading_pid.ki = 0.0;
  Frontseat fs(p);
  fs.set_nav(10.0, 1.0, 0.0);
  fs.set_helm(10.0, 1.0, 0.0);
  EXPECT_DOUBLE_EQ(fs.update(0.0).rudder_deg, 0.0);
  fs.set_nav(10.0, 1.0, 0.1);
  fs.set_helm(11.0, 1.0, 0.1);  // a 1 deg setpoint step: kp x 1 only
  EXPECT_DOUBLE_EQ(fs.update(0.1).rudder_deg, 0.9);
  fs.set_nav(359.0, 1.0, 0.2);  // the heading swings 11 deg to port, across 0/360
  fs.set_helm(11.0, 1.0, 0.2);
  // kp x 12 + kd x mean(0, +110 deg/s) = 10.8 + 0.6 x 55.
  EXPECT_NEAR(fs.update(0.2).rudder_deg, 0.9 * 12.0 + 0.6 * 55.0, 1e-9);
}

TEST(Frontseat, MixIsRudderOverFullMixRudder) {
  Frontseat fs(factor_mode());
  fs.set_nav(0.0, 1.0, 0.0);
  fs.set_helm(10.0, 1.5, 0.0);
  const FrontseatOutput out = fs.update(0.0);
  EXPECT_DOUBLE_EQ(out.thrust_pct, 60.0);
  EXPECT_DOUBLE_EQ(out.mix, 9.0 / 30.0);
  EXPECT_DOUBLE_EQ(out.thrusters.left_pct, 60.0 + 0.5 * 60.0 * 0.3);
  EXPECT_DOUBLE_EQ(out.thrusters.right_pct, 60.0 - 0.5 * 60.0 * 0.3);
}

TEST(Frontseat, HeadingIntegralIsLimited) {
  Frontseat fs(factor_mode());
  for (int i = 0; i <= 200; ++i) {
    const double t = 0.1 * i;
    fs.set_nav(0.0, 1.0, t);
    fs.set_helm(20.0, 1.0, t);
    fs.update(t);
  }
  // kp*e + kd*0 + I with I clamped to the 0.3 limit.
  fs.set_nav(0.0, 1.0, 20.1);
  fs.set_helm(20.0, 1.0, 20.1);
  EXPECT_NEAR(fs.update(20.1).rudder_deg, 0.9 * 20.0 + 0.3, 1e-12);
}

TEST(Frontseat, IncrementalSpeedPidAddsToLastThrust) {
  Frontseat fs(FrontseatParams{});  // M300 default: incremental, kp 1.0 per call
  fs.set_nav(0.0, 0.2, 0.0);
  fs.set_helm(0.0, 1.2, 0.0);
  EXPECT_DOUBLE_EQ(fs.update(0.0).thrust_pct, 1.0);
  EXPECT_DOUBLE_EQ(fs.update(0.1).thrust_pct, 2.0);
  fs.set_nav(0.0, 1.7, 0.2);
  EXPECT_DOUBLE_EQ(fs.update(0.2).thrust_pct, 1.5);
  fs.set_nav(0.0, 5.0, 0.3);
  EXPECT_DOUBLE_EQ(fs.update(0.3).thrust_pct, 0.0);  // never below zero
}

TEST(Frontseat, BrakingCapsTheThrustAtTheHoldingThrustAtOnce) {
  // Cruising at 1.3 m/s on 45 % thrust, the guard asks for 0.4 m/s: the loop alone takes the
  // thrust down by 0.9 % per call; braking drops it to 13 + 26 x 0.4 = 23.4 % at once, and lets
  // the loop work below that.
  FrontseatParams p;
  p.brake_base_pct = kM300BrakeBasePct;
  p.brake_pct_per_mps = kM300BrakePctPerMps;
  Frontseat fs(p);
  fs.set_nav(0.0, 0.0, 0.0);
  fs.set_helm(0.0, 45.0 / p.speed_pid.kp, 0.0);
  fs.update(0.0);  // thrust 45 %
  fs.set_nav(0.0, 1.3, 0.1);
  fs.set_helm(0.0, 0.4, 0.1);
  EXPECT_NEAR(fs.update(0.1).thrust_pct, 45.0 - 0.9, 1e-9);
  fs.set_brake(true);
  EXPECT_NEAR(fs.update(0.2).thrust_pct, 23.4, 1e-9);
  EXPECT_NEAR(fs.update(0.3).thrust_pct, 23.4 - 0.9, 1e-9);  // the loop goes on from there
  fs.set_nav(0.0, 0.3, 0.4);
  EXPECT_NEAR(fs.update(0.4).thrust_pct, 22.5 + 0.1, 1e-9);  // and back up, under the cap
  fs.set_brake(false);
  fs.set_helm(0.0, 1.3, 0.5);
  EXPECT_NEAR(fs.update(0.5).thrust_pct, 22.6 + 1.0, 1e-9);  // no cap once released
  // Both brake parameters 0 (the default): no cap.
  p.brake_base_pct = 0.0;
  p.brake_pct_per_mps = 0.0;
  Frontseat off(p);
  off.set_brake(true);
  off.set_nav(0.0, 0.0, 0.0);
  off.set_helm(0.0, 45.0, 0.0);
  EXPECT_NEAR(off.update(0.0).thrust_pct, 45.0, 1e-9);
}

TEST(Frontseat, ZeroDesiredSpeedGivesZeroThrustAndRudder) {
  Frontseat fs(factor_mode());
  fs.set_nav(0.0, 1.0, 0.0);
  fs.set_helm(90.0, 0.0, 0.0);
  const FrontseatOutput out = fs.update(0.0);
  EXPECT_EQ(out.status, FrontseatStatus::kZeroSpeed);
  EXPECT_EQ(out.thrust_pct, 0.0);
  EXPECT_EQ(out.rudder_deg, 0.0);
  EXPECT_EQ(out.thrusters.left_pct, 0.0);
  EXPECT_EQ(out.thrusters.right_pct, 0.0);
}

TEST(Frontseat, StaleOrMissingInputGivesZeroThrust) {
  Frontseat fs(factor_mode());
  EXPECT_EQ(fs.update(0.0).status, FrontseatStatus::kNoHelm);
  fs.set_helm(0.0, 1.0, 0.0);
  EXPECT_EQ(fs.update(0.0).status, FrontseatStatus::kNoNav);
  fs.set_nav(0.0, 1.0, 0.0);
  EXPECT_EQ(fs.update(1.9).status, FrontseatStatus::kActive);
  EXPECT_GT(fs.update(2.0).thrust_pct, 0.0);  // exactly 2 s old is still fresh
  fs.set_nav(0.0, 1.0, 2.5);
  FrontseatOutput out = fs.update(2.5);  // helm now 2.5 s old
  EXPECT_EQ(out.status, FrontseatStatus::kStaleHelm);
  EXPECT_EQ(out.thrusters.left_pct, 0.0);
  EXPECT_EQ(out.thrusters.right_pct, 0.0);
  fs.set_helm(0.0, 1.0, 3.0);
  out = fs.update(4.6);  // nav now 2.1 s old
  EXPECT_EQ(out.status, FrontseatStatus::kStaleNav);
  EXPECT_EQ(out.thrust_pct, 0.0);
}

TEST(Frontseat, NonFiniteInputsAreIgnored) {
  Frontseat fs(factor_mode());
  fs.set_helm(NAN, 1.0, 0.0);
  fs.set_nav(0.0, INFINITY, 0.0);
  EXPECT_EQ(fs.update(0.0).status, FrontseatStatus::kNoHelm);
}

TEST(FrontseatParams, BadValuesThrowNamingKey) {
  const auto msg = [](FrontseatParams p) {
    try {
      p.validate();
    } catch (const ConfigError& e) {
      return std::string(e.what());
    }
    return std::string("no throw");
  };
  FrontseatParams p;
  EXPECT_EQ(msg(p), "no throw");
  p.heading_pid.kp = -1.0;
  EXPECT_EQ(msg(p), "frontseat.heading_pid.kp = -1: must be >= 0");
  p = {};
  p.speed_pid.integral_limit = NAN;
  EXPECT_EQ(msg(p), "frontseat.speed_pid.integral_limit = nan: must be a finite number");
  p = {};
  p.speed_factor_pct_per_mps = -1.0;
  EXPECT_EQ(msg(p), "frontseat.speed_factor_pct_per_mps = -1: must be >= 0");
  p = {};
  p.max_rudder_deg = 0.0;
  EXPECT_EQ(msg(p), "frontseat.max_rudder_deg = 0: must be > 0");
  p = {};
  p.full_mix_rudder_deg = -30.0;
  EXPECT_EQ(msg(p), "frontseat.full_mix_rudder_deg = -30: must be > 0");
  p = {};
  p.max_thrust_pct = 120.0;
  EXPECT_EQ(msg(p), "frontseat.max_thrust_pct = 120: must be in [0, 100]");
  p = {};
  p.min_speed_mps = -0.1;
  EXPECT_EQ(msg(p), "frontseat.min_speed_mps = -0.1: must be >= 0");
  p = {};
  p.stale_timeout_s = 0.0;
  EXPECT_EQ(msg(p), "frontseat.stale_timeout_s = 0: must be > 0");
  p = {};
  p.control_period_s = 3.0;
  EXPECT_EQ(msg(p),
            "frontseat.control_period_s = 3: must be shorter than frontseat.stale_timeout_s");
  p = {};
  p.control_period_s = NAN;
  EXPECT_EQ(msg(p), "frontseat.control_period_s = nan: must be a finite number");
}

TEST(Frontseat, PivotsOnTheSpotTowardsTheHelmsHeadingThenDrivesAsUsual) {
  const FrontseatParams p;
  Frontseat fs(p);
  fs.set_pivot(true);
  fs.set_nav(0.0, 0.0, 0.0);
  fs.set_helm(90.0, 0.0, 0.0);  // to starboard: port thruster ahead, starboard astern
  FrontseatOutput out = fs.update(0.0);
  EXPECT_EQ(out.status, FrontseatStatus::kActive);
  EXPECT_DOUBLE_EQ(out.thrusters.left_pct, p.pivot_forward_pct);
  EXPECT_DOUBLE_EQ(out.thrusters.right_pct, -p.pivot_reverse_pct);
  fs.set_helm(270.0, 0.0, 0.1);  // to port
  out = fs.update(0.1);
  EXPECT_DOUBLE_EQ(out.thrusters.left_pct, -p.pivot_reverse_pct);
  EXPECT_DOUBLE_EQ(out.thrusters.right_pct, p.pivot_forward_pct);
  // Within pivot_done_deg: the usual chain, here zero speed and so zero thrust.
  fs.set_helm(p.pivot_done_deg - 1.0, 0.0, 0.2);
  out = fs.update(0.2);
  EXPECT_EQ(out.status, FrontseatStatus::kZeroSpeed);
  EXPECT_DOUBLE_EQ(out.thrusters.left_pct, 0.0);
  // Off, or with no reverse configured, never a negative input.
  fs.set_helm(90.0, 0.0, 0.3);
  fs.set_pivot(false);
  EXPECT_DOUBLE_EQ(fs.update(0.3).thrusters.right_pct, 0.0);
  FrontseatParams no_reverse;
  no_reverse.pivot_reverse_pct = 0.0;
  Frontseat fs2(no_reverse);
  fs2.set_pivot(true);
  fs2.set_nav(0.0, 0.0, 0.0);
  fs2.set_helm(90.0, 0.5, 0.0);
  out = fs2.update(0.0);
  EXPECT_GE(out.thrusters.left_pct, 0.0);
  EXPECT_GE(out.thrusters.right_pct, 0.0);
}

TEST(Frontseat, APivotStillStopsOnStaleInputs) {
  Frontseat fs(FrontseatParams{});
  fs.set_pivot(true);
  fs.set_nav(0.0, 0.0, 0.0);
  fs.set_helm(90.0, 0.0, 0.0);
  EXPECT_EQ(fs.update(5.0).status, FrontseatStatus::kStaleHelm);
}

// Heading east while the wind sets the hull south at 0.3 m/s: with crab compensation the
// helm's 90 deg is a course over ground, so the bow is held 14 deg to port of it; without, the
// frontseat steers 90 as a heading and the track runs off to starboard.
TEST(Frontseat, SteersTheHelmsCourseLessTheMeasuredCrab) {
  for (const bool crab_on : {false, true}) {
    FrontseatParams p = factor_mode();
    p.crab.time_constant_s = crab_on ? 5.0 : 0.0;
    Frontseat fs(p);
    NavState nav;
    for (int i = 0; i < 600; ++i) {
      nav.x_m += 1.2 * 0.1;
      nav.y_m -= 0.3 * 0.1;
      nav.stamp_s += 0.1;
      nav.heading_deg = 90.0;
      nav.speed_mps = std::hypot(1.2, 0.3);
      fs.set_nav(nav);
    }
    fs.set_helm(90.0, 1.2, nav.stamp_s);
    const FrontseatOutput out = fs.update(nav.stamp_s);
    const double crab_deg = crab_on ? rad_to_deg(std::atan2(0.3, nav.speed_mps)) : 0.0;
    EXPECT_NEAR(out.crab_deg, crab_deg, 0.05) << "crab " << crab_on;
    EXPECT_NEAR(out.rudder_deg, -0.9 * crab_deg, 0.05) << "crab " << crab_on;
  }
}

}  // namespace
}  // namespace convoy::frontseat
