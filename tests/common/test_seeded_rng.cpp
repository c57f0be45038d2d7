#include "convoy/common/seeded_rng.h"

#include <gtest/gtest.h>

#include <cmath>

namespace convoy {
namespace {

TEST(SeededRng, SameSeedSameSequence) {
  SeededRng a(42), b(42), c(43);
  bool differs = false;
  for (int i = 0; i < 100; ++i) {
    const double x = a.normal();
    EXPECT_EQ(x, b.normal());
    differs |= x != c.normal();
  }
  EXPECT_TRUE(differs);
}

TEST(SeededRng, UniformInUnitInterval) {
  SeededRng r(7);
  for (int i = 0; i < 10000; ++i) {
    const double u = r.uniform();
    ASSERT_GE(u, 0.0);
    ASSERT_LT(u, 1.0);
  }
}

TEST(SeededRng, NormalMomentsMatch) {
  SeededRng r(1);
  const int n = 200000;
  double sum = 0.0, sum_sq = 0.0;
  for (int i = 0; i < n; ++i) {
    const double x = r.normal();
    sum += x;
    sum_sq += x * x;
  }
  const double mean = sum / n;
  const double var = sum_sq / n - mean * mean;
  EXPECT_NEAR(mean, 0.0, 0.01);  // std error 0.0022
  EXPECT_NEAR(var, 1.0, 0.02);
}

}  // namespace
}  // namespace convoy
