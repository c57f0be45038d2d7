#include "convoy/network/loss_process.h"

#include <gtest/gtest.h>

#include <vector>

namespace convoy::network {
namespace {

std::vector<bool> draws(const LossModel& m, std::uint64_t seed, int n) {
  LossProcess p(m, seed);
  std::vector<bool> out;
  for (int i = 0; i < n; ++i) out.push_back(p.lose());
  return out;
}

LossModel bernoulli(double p) {
  LossModel m;
  m.kind = LossModel::Kind::kBernoulli;
  m.p = p;
  return m;
}

TEST(LossProcess, NoneNeverLoses) {
  for (bool lost : draws(LossModel{}, 1, 1000)) EXPECT_FALSE(lost);
}

TEST(LossProcess, ASeedGivesOneExactPattern) {
  const auto a = draws(bernoulli(0.3), 42, 5000);
  EXPECT_EQ(a, draws(bernoulli(0.3), 42, 5000));
  EXPECT_NE(a, draws(bernoulli(0.3), 43, 5000));
  // The pattern is the seeded uniform draws below p, so it is known in advance.
  SeededRng rng(42);
  for (std::size_t i = 0; i < a.size(); ++i) ASSERT_EQ(a[i], rng.uniform() < 0.3) << i;
}

TEST(LossProcess, BernoulliRateIsItsProbability) {
  int lost = 0;
  for (bool l : draws(bernoulli(0.3), 7, 100000)) lost += l ? 1 : 0;
  EXPECT_NEAR(lost / 100000.0, 0.3, 0.005);
  for (bool l : draws(bernoulli(1.0), 7, 100)) EXPECT_TRUE(l);
  for (bool l : draws(bernoulli(0.0), 7, 100)) EXPECT_FALSE(l);
}

TEST(LossProcess, GilbertElliottLosesInBurstsAtItsMeanRate) {
  LossModel m;
  m.kind = LossModel::Kind::kGilbertElliott;
  m.p_good_to_bad = 0.02;
  m.p_bad_to_good = 0.2;  // bursts of 5 packets on average
  m.loss_good = 0.0;
  m.loss_bad = 1.0;
  const auto d = draws(m, 3, 200000);
  int lost = 0;
  int bursts = 0;
  for (std::size_t i = 0; i < d.size(); ++i) {
    lost += d[i] ? 1 : 0;
    if (d[i] && (i == 0 || !d[i - 1])) ++bursts;
  }
  EXPECT_NEAR(lost / 200000.0, m.mean_loss(), 0.01);
  EXPECT_NEAR(static_cast<double>(lost) / bursts, 1.0 / m.p_bad_to_good, 0.3);
}

TEST(LinkSeed, EveryPartChangesTheSeed) {
  const auto base = link_seed(1, 0, 0, "abe", "ben", 1);
  EXPECT_EQ(base, link_seed(1, 0, 0, "abe", "ben", 1));
  EXPECT_NE(base, link_seed(2, 0, 0, "abe", "ben", 1));
  EXPECT_NE(base, link_seed(1, 1, 0, "abe", "ben", 1));
  EXPECT_NE(base, link_seed(1, 0, 1, "abe", "ben", 1));
  EXPECT_NE(base, link_seed(1, 0, 0, "ben", "abe", 1));
  EXPECT_NE(base, link_seed(1, 0, 0, "abe", "ben", 2));
}

}  // namespace
}  // namespace convoy::network
