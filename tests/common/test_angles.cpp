#include "convoy/common/angles.h"

#include <gtest/gtest.h>

#include <cmath>

namespace convoy {
namespace {

TEST(WrapDeg180, EdgeTable) {
  EXPECT_DOUBLE_EQ(wrap_deg_180(0.0), 0.0);
  EXPECT_DOUBLE_EQ(wrap_deg_180(180.0), 180.0);
  EXPECT_DOUBLE_EQ(wrap_deg_180(-180.0), 180.0);  // (-180, 180]: -180 maps to +180
  EXPECT_DOUBLE_EQ(wrap_deg_180(181.0), -179.0);
  EXPECT_DOUBLE_EQ(wrap_deg_180(-181.0), 179.0);
  EXPECT_DOUBLE_EQ(wrap_deg_180(359.0), -1.0);
  EXPECT_DOUBLE_EQ(wrap_deg_180(1.0 - 359.0), 2.0);
  EXPECT_DOUBLE_EQ(wrap_deg_180(359.0 - 1.0), -2.0);
  EXPECT_DOUBLE_EQ(wrap_deg_180(720.0 + 90.0), 90.0);
  EXPECT_DOUBLE_EQ(wrap_deg_180(-540.0), 180.0);
  EXPECT_TRUE(std::isnan(wrap_deg_180(NAN)));
}

TEST(WrapDeg360, EdgeTable) {
  EXPECT_DOUBLE_EQ(wrap_deg_360(0.0), 0.0);
  EXPECT_DOUBLE_EQ(wrap_deg_360(360.0), 0.0);
  EXPECT_DOUBLE_EQ(wrap_deg_360(-1.0), 359.0);
  EXPECT_DOUBLE_EQ(wrap_deg_360(361.0), 1.0);
  EXPECT_DOUBLE_EQ(wrap_deg_360(-720.0), 0.0);
  EXPECT_LT(wrap_deg_360(-1e-17), 360.0);
}

TEST(WrapRadPi, EdgeTable) {
  EXPECT_DOUBLE_EQ(wrap_rad_pi(kPi), kPi);
  EXPECT_DOUBLE_EQ(wrap_rad_pi(-kPi), kPi);
  EXPECT_NEAR(wrap_rad_pi(3.0 * kPi / 2.0), -kPi / 2.0, 1e-12);
}

TEST(BearingDeg, CompassConvention) {
  EXPECT_DOUBLE_EQ(bearing_deg(0.0, 1.0), 0.0);     // north
  EXPECT_DOUBLE_EQ(bearing_deg(1.0, 0.0), 90.0);    // east
  EXPECT_DOUBLE_EQ(bearing_deg(0.0, -1.0), 180.0);  // south
  EXPECT_DOUBLE_EQ(bearing_deg(-1.0, 0.0), 270.0);  // west
  EXPECT_DOUBLE_EQ(bearing_deg(1.0, 1.0), 45.0);
  EXPECT_DOUBLE_EQ(bearing_deg(0.0, 0.0), 0.0);
}

TEST(DegRad, RoundTrip) {
  EXPECT_DOUBLE_EQ(deg_to_rad(180.0), kPi);
  EXPECT_DOUBLE_EQ(rad_to_deg(kPi / 2.0), 90.0);
}

}  // namespace
}  // namespace convoy
