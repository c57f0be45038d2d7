#include "convoy/frontseat/thrust_mixer.h"

#include <gtest/gtest.h>

#include <cmath>

namespace convoy::frontseat {
namespace {

TEST(MixThrust, Eq10) {
  const ThrusterPair p = mix_thrust(60.0, 0.5);
  EXPECT_DOUBLE_EQ(p.left_pct, 60.0 + 15.0);
  EXPECT_DOUBLE_EQ(p.right_pct, 60.0 - 15.0);
  const ThrusterPair s = mix_thrust(40.0, 0.0);
  EXPECT_DOUBLE_EQ(s.left_pct, 40.0);
  EXPECT_DOUBLE_EQ(s.right_pct, 40.0);
  const ThrusterPair l = mix_thrust(50.0, -1.0);
  EXPECT_DOUBLE_EQ(l.left_pct, 25.0);
  EXPECT_DOUBLE_EQ(l.right_pct, 75.0);
}

TEST(MixThrust, ClampsInputsAndOutputs) {
  const ThrusterPair hi = mix_thrust(90.0, 1.0);  // 135 -> 100
  EXPECT_DOUBLE_EQ(hi.left_pct, 100.0);
  EXPECT_DOUBLE_EQ(hi.right_pct, 45.0);
  const ThrusterPair over = mix_thrust(150.0, 3.0);  // thrust -> 100, mix -> 1
  EXPECT_DOUBLE_EQ(over.left_pct, 100.0);
  EXPECT_DOUBLE_EQ(over.right_pct, 50.0);
  const ThrusterPair neg = mix_thrust(-20.0, 0.5);  // no reverse
  EXPECT_DOUBLE_EQ(neg.left_pct, 0.0);
  EXPECT_DOUBLE_EQ(neg.right_pct, 0.0);
  const ThrusterPair nan = mix_thrust(NAN, 0.2);
  EXPECT_DOUBLE_EQ(nan.left_pct, 0.0);
  EXPECT_DOUBLE_EQ(nan.right_pct, 0.0);
  const ThrusterPair nan_mix = mix_thrust(50.0, NAN);
  EXPECT_DOUBLE_EQ(nan_mix.left_pct, 0.0);
}

}  // namespace
}  // namespace convoy::frontseat
