#include "convoy/network/impairment.h"

#include <gtest/gtest.h>

#include <vector>

#include "convoy/common/validation.h"

namespace convoy::network {
namespace {

using Fate = ReceiveVerdict::Fate;

Scenario scenario(std::vector<Phase> phases, std::uint64_t seed = 5) {
  Scenario s;
  s.seed = seed;
  s.phases = std::move(phases);
  return s;
}

Phase always(LinkRule r) {
  Phase p;
  p.rules.push_back(std::move(r));
  return p;
}

LinkRule loss(double p) {
  LinkRule r;
  r.loss.kind = LossModel::Kind::kBernoulli;
  r.loss.p = p;
  return r;
}

std::vector<bool> pattern(Impairment& imp, const std::string& sender, int n) {
  std::vector<bool> out;
  for (int i = 0; i < n; ++i) {
    out.push_back(imp.on_receive(sender, 1.0, i * 0.01).fate == Fate::kDelivered);
  }
  return out;
}

TEST(Impairment, ASeededDropPatternIsExactPerLink) {
  Impairment a(scenario({always(loss(0.3))}), "ben");
  Impairment b(scenario({always(loss(0.3))}), "ben");
  const auto from_abe = pattern(a, "abe", 2000);
  EXPECT_EQ(from_abe, pattern(b, "abe", 2000));
  // Another link draws its own sequence; interleaving links does not change either.
  Impairment c(scenario({always(loss(0.3))}), "ben");
  std::vector<bool> abe_interleaved;
  for (int i = 0; i < 2000; ++i) {
    c.on_receive("cal", 1.0, i * 0.01);
    abe_interleaved.push_back(c.on_receive("abe", 1.0, i * 0.01).fate == Fate::kDelivered);
  }
  EXPECT_EQ(from_abe, abe_interleaved);
  EXPECT_NE(from_abe, pattern(a, "cal", 2000));
  // The pattern is the link's seeded draws, known in advance.
  LossProcess expected(loss(0.3).loss, link_seed(5, 0, 0, "abe", "ben", 1));
  for (std::size_t i = 0; i < from_abe.size(); ++i) ASSERT_EQ(from_abe[i], !expected.lose());
  const auto& n = a.link_counters().at("abe");
  EXPECT_EQ(n.received, 2000u);
  EXPECT_NEAR(static_cast<double>(n.lost) / 2000.0, 0.3, 0.03);
}

TEST(Impairment, NeverDegradesItselfOrTheSimServer) {
  LinkRule cut;
  cut.cut = true;
  Impairment imp(scenario({always(cut)}), "ben");
  EXPECT_EQ(imp.on_receive("ben", 1.0, 0.0).fate, Fate::kDelivered);
  EXPECT_EQ(imp.on_receive("sim_server", 1.0, 0.0).fate, Fate::kDelivered);
  EXPECT_EQ(imp.on_receive("abe", 1.0, 0.0).fate, Fate::kCut);
  EXPECT_EQ(imp.on_receive("", 1.0, 0.0).fate, Fate::kCut);  // unknown: "every host"
}

TEST(Impairment, APartitionOpensAndClosesOnTime) {
  Phase p;
  p.start_s = 60.0;
  p.duration_s = 30.0;
  LinkRule r;
  r.from = {"cal"};
  r.both_ways = true;
  r.cut = true;
  p.rules.push_back(r);
  Impairment ben(scenario({p}), "ben");
  Impairment cal(scenario({p}), "cal");
  EXPECT_EQ(ben.on_receive("cal", 59.99, 0.0).fate, Fate::kDelivered);
  EXPECT_EQ(ben.on_receive("cal", 60.0, 0.0).fate, Fate::kCut);
  EXPECT_EQ(cal.on_receive("ben", 60.0, 0.0).fate, Fate::kCut);  // both ways
  EXPECT_EQ(ben.on_receive("abe", 75.0, 0.0).fate, Fate::kDelivered);
  EXPECT_EQ(ben.on_receive("cal", 89.99, 0.0).fate, Fate::kCut);
  EXPECT_EQ(ben.on_receive("cal", 90.0, 0.0).fate, Fate::kDelivered);
  EXPECT_EQ(ben.link_counters().at("cal").cut, 2u);
}

TEST(Impairment, AOneWayCutLeavesTheOtherWayOpen) {
  LinkRule r;
  r.from = {"abe"};
  r.to = {"ground_station"};
  r.cut = true;
  Impairment gs(scenario({always(r)}), "ground_station");
  Impairment abe(scenario({always(r)}), "abe");
  EXPECT_EQ(gs.on_receive("abe", 1.0, 0.0).fate, Fate::kCut);
  EXPECT_EQ(abe.on_receive("ground_station", 1.0, 0.0).fate, Fate::kDelivered);
}

TEST(Impairment, DelayWithoutReorderingKeepsTheOrder) {
  LinkRule r;
  r.delay.delay_s = 0.3;
  r.delay.jitter_s = 0.06;
  Impairment imp(scenario({always(r)}), "ben");
  double last = -1.0;
  double sum = 0.0;
  for (int i = 0; i < 1000; ++i) {
    const double now = i * 0.001;  // packets 1 ms apart, jitter +-60 ms
    const auto v = imp.on_receive("abe", 1.0, now);
    ASSERT_EQ(v.fate, Fate::kDelivered);
    ASSERT_GE(v.deliver_s, last) << i;
    ASSERT_GE(v.deliver_s - now, 0.24 - 1e-12);
    last = v.deliver_s;
    sum += v.deliver_s - now;
  }
  EXPECT_GT(sum / 1000.0, 0.3);  // waiting behind late packets adds to the mean
}

TEST(Impairment, DelayWithReorderingLetsPacketsOvertake) {
  LinkRule r;
  r.delay.delay_s = 0.3;
  r.delay.jitter_s = 0.06;
  r.delay.reorder = true;
  Impairment imp(scenario({always(r)}), "ben");
  int overtaken = 0;
  double last = -1.0;
  double sum = 0.0;
  for (int i = 0; i < 1000; ++i) {
    const double now = i * 0.001;
    const auto v = imp.on_receive("abe", 1.0, now);
    const double d = v.deliver_s - now;
    ASSERT_GE(d, 0.24 - 1e-12);
    ASSERT_LE(d, 0.36 + 1e-12);
    if (v.deliver_s < last) ++overtaken;
    last = v.deliver_s;
    sum += d;
  }
  EXPECT_GT(overtaken, 300);
  EXPECT_NEAR(sum / 1000.0, 0.3, 0.005);
}

TEST(Impairment, OverlappingRulesCombine) {
  LinkRule slow;
  slow.delay.delay_s = 0.1;
  LinkRule slower;
  slower.delay.delay_s = 0.2;
  slower.to = {"ben"};
  Phase p;
  p.rules = {slow, slower};
  Impairment imp(scenario({p}), "ben");
  EXPECT_DOUBLE_EQ(imp.on_receive("abe", 1.0, 10.0).deliver_s, 10.3);
}

TEST(Impairment, DuplicatesAtItsRate) {
  LinkRule r;
  r.duplicate_p = 0.1;
  Impairment imp(scenario({always(r)}), "ben");
  int copies = 0;
  for (int i = 0; i < 10000; ++i) copies += imp.on_receive("abe", 1.0, 0.0).copies;
  EXPECT_NEAR(copies - 10000, 1000, 100);
  EXPECT_EQ(imp.link_counters().at("abe").duplicated, static_cast<std::uint64_t>(copies - 10000));
}

TEST(Impairment, CapsShapeWhatThisHostSends) {
  LinkRule r;
  r.cap.rate_bps = 80e3;  // 10 000 B per sim s
  r.cap.bucket_bytes = 3000.0;
  r.cap.queue_s = 0.5;
  Impairment imp(scenario({always(r)}), "abe");
  EXPECT_TRUE(imp.shaping(1.0));
  EXPECT_DOUBLE_EQ(*imp.on_send(1.0, 0.0, 3000), 0.0);
  EXPECT_DOUBLE_EQ(*imp.on_send(1.0, 0.0, 1000), 0.1);
  EXPECT_FALSE(imp.on_send(1.0, 0.0, 5000));  // would wait 0.6 s
  EXPECT_EQ(imp.send_counters().datagrams, 3u);
  EXPECT_EQ(imp.send_counters().shaped, 1u);
  EXPECT_EQ(imp.send_counters().cap_dropped, 1u);
  Impairment other(scenario({always(r)}), "sim_server");
  EXPECT_FALSE(other.shaping(1.0));
}

TEST(Impairment, ASharedCapGivesEachSenderItsShare) {
  LinkRule r;
  r.from = {"abe", "ben", "cal", "deb"};
  r.cap.rate_bps = 64e3;  // 2000 B/s each
  r.cap.shared = true;
  r.cap.queue_s = 100.0;
  Impairment imp(scenario({always(r)}), "abe");
  imp.on_send(1.0, 0.0, 3000);  // the burst
  EXPECT_DOUBLE_EQ(*imp.on_send(1.0, 0.0, 2000), 1.0);
}

TEST(Impairment, RejectsAnInvalidScenario) {
  EXPECT_THROW(Impairment(scenario({always(loss(2.0))}), "abe"), ConfigError);
}

}  // namespace
}  // namespace convoy::network
