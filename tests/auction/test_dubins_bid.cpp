#include "convoy/auction/dubins_bid.h"

#include <gtest/gtest.h>

#include <cmath>

#include "convoy/common/angles.h"

namespace convoy::auction {
namespace {

constexpr double kR = 5.0;
const double kArcStepM = kR * deg_to_rad(5.0);  // one 5-degree step of the walk

TEST(DubinsBid, TargetStraightAheadCostsTheDistance) {
  const DubinsBid b = dubins_bid(0.0, 0.0, 0.0, 0.0, 30.0, kR);
  EXPECT_DOUBLE_EQ(b.cost_m, 30.0);
  EXPECT_DOUBLE_EQ(b.straight_lead_m, 0.0);
  EXPECT_DOUBLE_EQ(b.arc_m, 0.0);
  EXPECT_DOUBLE_EQ(b.final_m, 30.0);
}

TEST(DubinsBid, TargetStraightAheadOnOtherHeadings) {
  // (sin, cos) of 90/180 deg are not exact; the cost is D within one walk step's rounding.
  for (const double h : {45.0, 90.0, 180.0, 270.0}) {
    const double hr = deg_to_rad(h);
    const DubinsBid b =
        dubins_bid(1.0, 2.0, h, 1.0 + 30.0 * std::sin(hr), 2.0 + 30.0 * std::cos(hr), kR);
    EXPECT_NEAR(b.cost_m, 30.0, 1e-3) << h;
    EXPECT_DOUBLE_EQ(b.straight_lead_m, 0.0) << h;
  }
}

/// Turn-then-tangent length to a target behind at distance d: a half turn plus the arc to the
/// tangent point, 2 atan(R / d), then the tangent of length d.
double behind_cost(double d) {
  return kR * (kPi + 2.0 * std::atan(kR / d)) + d;
}

TEST(DubinsBid, TargetDirectlyBehindPaysTheHalfTurn) {
  const double d = 50.0;
  const DubinsBid b = dubins_bid(0.0, 0.0, 0.0, 0.0, -d, kR);
  EXPECT_DOUBLE_EQ(b.straight_lead_m, 0.0);
  EXPECT_NEAR(b.cost_m, behind_cost(d), kArcStepM);
  // The brief's form: half a circle plus the distance from where the half turn ends, (2R, 0).
  EXPECT_NEAR(b.cost_m, kPi * kR + std::hypot(2.0 * kR, d), kArcStepM);
  EXPECT_GE(b.arc_m, kPi * kR - 1e-9);
}

TEST(DubinsBid, TargetDirectlyBehindOnAnotherHeading) {
  const double d = 50.0;
  const DubinsBid b = dubins_bid(0.0, 0.0, 90.0, -d, 0.0, kR);  // heading east, target west
  EXPECT_NEAR(b.cost_m, behind_cost(d), kArcStepM);
}

TEST(DubinsBid, TargetJustOffTheSternPaysTheHalfTurn) {
  const double d = 50.0;
  for (const double off : {0.01, -0.01}) {
    const DubinsBid b = dubins_bid(0.0, 0.0, 0.0, off, -d, kR);
    EXPECT_NEAR(b.cost_m, behind_cost(d), kArcStepM) << off;
  }
}

TEST(DubinsBid, TargetAbeamInsideTheCircleRunsStraightFirst) {
  // 1 m to starboard, R = 5: the circle centre (5, s) is 5 m from the target at s = 3.
  const DubinsBid b = dubins_bid(0.0, 0.0, 0.0, 1.0, 0.0, kR);
  EXPECT_GT(b.straight_lead_m, 0.0);
  EXPECT_NEAR(b.straight_lead_m, 3.0, 0.5);
}

TEST(DubinsBid, TargetAbeamInsideTheCircleCostsLessThanOneFullCircle) {
  // After the 3 m run the target lies on the circle at compass 233.13 deg round the centre,
  // 323.13 deg of starboard turn from the start at 270 deg.
  const DubinsBid b = dubins_bid(0.0, 0.0, 0.0, 1.0, 0.0, kR);
  EXPECT_LT(b.arc_m, 2.0 * kPi * kR);
  EXPECT_NEAR(b.cost_m, 3.0 + kR * deg_to_rad(323.13), kArcStepM + 0.5);
}

TEST(DubinsBid, PortAndStarboardMirrorsCostTheSame) {
  const double targets[][2] = {{1.0, 0.0},  {20.0, 0.0}, {3.0, 4.0},  {7.0, -12.0},
                               {2.0, -2.0}, {40.0, 1.0}, {0.5, 30.0}, {15.0, -50.0}};
  for (const auto& t : targets) {
    const DubinsBid s = dubins_bid(0.0, 0.0, 0.0, t[0], t[1], kR);
    const DubinsBid p = dubins_bid(0.0, 0.0, 0.0, -t[0], t[1], kR);
    EXPECT_NEAR(s.cost_m, p.cost_m, 1e-9) << t[0] << "," << t[1];
    EXPECT_NEAR(s.straight_lead_m, p.straight_lead_m, 1e-12);
  }
}

TEST(DubinsBid, AbeamOutsideTheCircleClosedForm) {
  // Target (20, 0), circle centre (5, 0): tangent length sqrt(15^2 - 5^2); the tangent point
  // is acos(5/15) short of the target direction (east), reached clockwise from west.
  const DubinsBid b = dubins_bid(0.0, 0.0, 0.0, 20.0, 0.0, kR);
  const double arc = kR * (kPi - std::acos(kR / 15.0));
  const double tangent = std::sqrt(15.0 * 15.0 - kR * kR);
  EXPECT_DOUBLE_EQ(b.straight_lead_m, 0.0);
  EXPECT_NEAR(b.cost_m, arc + tangent, kArcStepM);
  EXPECT_GE(b.arc_m, arc - 1e-9);
}

TEST(DubinsBid, CostIsAtLeastTheEuclideanDistanceAndSumsItsParts) {
  for (int h = 0; h < 360; h += 30) {
    for (int ix = -4; ix <= 4; ++ix) {
      for (int iy = -4; iy <= 4; ++iy) {
        const double tx = 3.5 * ix + 0.3;
        const double ty = 3.5 * iy - 0.2;
        const DubinsBid b = dubins_bid(0.0, 0.0, static_cast<double>(h), tx, ty, kR);
        EXPECT_GE(b.cost_m, std::hypot(tx, ty) - 1e-9) << h << " " << tx << " " << ty;
        EXPECT_NEAR(b.cost_m, b.straight_lead_m + b.arc_m + b.final_m, 1e-9);
      }
    }
  }
}

TEST(DubinsBid, CostIsTranslationInvariant) {
  const DubinsBid a = dubins_bid(0.0, 0.0, 30.0, 10.0, -20.0, kR);
  const DubinsBid b = dubins_bid(100.0, -50.0, 30.0, 110.0, -70.0, kR);
  EXPECT_NEAR(a.cost_m, b.cost_m, 1e-9);
}

}  // namespace
}  // namespace convoy::auction
