#include "convoy/frontseat/scalar_pid.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "convoy/common/validation.h"

namespace convoy::frontseat {
namespace {

TEST(ScalarPid, ProportionalOnlyOnFirstCall) {
  ScalarPid pid({.kp = 2.0, .ki = 1.0, .kd = 5.0, .integral_limit = 10.0});
  EXPECT_DOUBLE_EQ(pid.run(3.0, 0.0), 6.0);  // no derivative, no integral yet
}

TEST(ScalarPid, IntegralAccumulatesKiWeightedAndClamps) {
  ScalarPid pid({.kp = 0.0, .ki = 0.5, .kd = 0.0, .integral_limit = 0.3});
  pid.run(0.4, 0.0);
  EXPECT_DOUBLE_EQ(pid.run(0.4, 0.1), 0.5 * 0.4 * 0.1);
  EXPECT_DOUBLE_EQ(pid.integral(), 0.02);
  for (int i = 2; i < 100; ++i) pid.run(0.4, 0.1 * i);
  EXPECT_DOUBLE_EQ(pid.integral(), 0.3);  // clamped at +limit
  for (int i = 100; i < 300; ++i) pid.run(-5.0, 0.1 * i);
  EXPECT_DOUBLE_EQ(pid.integral(), -0.3);  // and at -limit
}

TEST(ScalarPid, DerivativeOnASeparateSignalIgnoresErrorSteps) {
  ScalarPid pid({.kp = 1.0, .ki = 0.0, .kd = 2.0});
  EXPECT_DOUBLE_EQ(pid.run(0.0, 0.0, 5.0), 0.0);
  // The error steps by 1 but the derivative signal holds: proportional term only.
  EXPECT_DOUBLE_EQ(pid.run(1.0, 0.1, 5.0), 1.0);
  // The signal moves by -0.2 in 0.1 s: rates -2 and 0 averaged, times kd = 2.
  EXPECT_NEAR(pid.run(1.0, 0.2, 4.8), 1.0 + 2.0 * (-2.0 + 0.0) / 2.0, 1e-12);
}

TEST(ScalarPid, ZeroKiKeepsNoIntegral) {
  ScalarPid pid({.kp = 1.0, .ki = 0.0, .kd = 0.0, .integral_limit = 5.0});
  for (int i = 0; i < 10; ++i) pid.run(1.0, 0.1 * i);
  EXPECT_EQ(pid.integral(), 0.0);
}

TEST(ScalarPid, DerivativeIsMeanOfLastNineSamples) {
  ScalarPid pid({.kp = 0.0, .ki = 0.0, .kd = 1.0});
  // Error rates 1, 2, ..., 12 per second over 0.1 s steps.
  double e = 0.0;
  pid.run(e, 0.0);
  for (int k = 1; k <= 12; ++k) {
    e += 0.1 * k;
    const double out = pid.run(e, 0.1 * k);
    const int first = std::max(1, k - 8);
    double mean = 0.0;
    for (int j = first; j <= k; ++j) mean += j;
    mean /= (k - first + 1);
    EXPECT_NEAR(out, mean, 1e-9) << "step " << k;
  }
}

TEST(ScalarPid, OutputClampAndNonAdvancingTime) {
  ScalarPid pid({.kp = 10.0, .output_limit = 25.0});
  EXPECT_DOUBLE_EQ(pid.run(100.0, 1.0), 25.0);
  EXPECT_DOUBLE_EQ(pid.run(-100.0, 2.0), -25.0);
  EXPECT_DOUBLE_EQ(pid.run(1.0, 2.0), -25.0);  // same time: previous output
  EXPECT_DOUBLE_EQ(pid.run(1.0, 1.5), -25.0);  // time went back: previous output
}

TEST(ScalarPid, LongGapRestartsInsteadOfIntegratingTheGap) {
  ScalarPid pid({.kp = 0.0, .ki = 1.0, .kd = 1.0, .integral_limit = 100.0, .max_gap_s = 1.0});
  pid.run(1.0, 0.0);
  pid.run(1.0, 0.5);
  EXPECT_DOUBLE_EQ(pid.integral(), 0.5);
  EXPECT_DOUBLE_EQ(pid.run(4.0, 30.0), 0.0);  // restarted: first-call semantics
  EXPECT_DOUBLE_EQ(pid.integral(), 0.0);
}

TEST(PidGains, BadGainsThrowNamingKey) {
  const auto msg = [](PidGains g) {
    try {
      g.validate("frontseat.heading_pid");
    } catch (const ConfigError& e) {
      return std::string(e.what());
    }
    return std::string("no throw");
  };
  EXPECT_EQ(msg({.kp = -1.0}), "frontseat.heading_pid.kp = -1: must be >= 0");
  EXPECT_EQ(msg({.ki = NAN}), "frontseat.heading_pid.ki = nan: must be a finite number");
  EXPECT_EQ(msg({.kd = -0.1}), "frontseat.heading_pid.kd = -0.1: must be >= 0");
  EXPECT_EQ(msg({.integral_limit = -1.0}),
            "frontseat.heading_pid.integral_limit = -1: must be >= 0");
  EXPECT_EQ(msg({.output_limit = 0.0}), "frontseat.heading_pid.output_limit = 0: must be > 0");
  EXPECT_EQ(msg({.max_gap_s = 0.0}), "frontseat.heading_pid.max_gap_s = 0: must be > 0");
}

}  // namespace
}  // namespace convoy::frontseat
