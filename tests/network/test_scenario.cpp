#include "convoy/network/scenario.h"

#include <gtest/gtest.h>

#include "convoy/common/validation.h"

namespace convoy::network {
namespace {

TEST(LinkRule, EmptyListsCoverEveryHostButTheSimServer) {
  LinkRule r;
  EXPECT_TRUE(r.covers("abe", "ben"));
  EXPECT_TRUE(r.covers("", "ben"));  // a sender not known yet
  EXPECT_FALSE(r.covers("sim_server", "ben"));
  EXPECT_FALSE(r.covers("abe", "abe"));  // never a host to itself
}

TEST(LinkRule, NamedSetsAreOneWayUnlessBothWays) {
  LinkRule r;
  r.from = {"cal"};
  r.to = {"abe", "ben"};
  EXPECT_TRUE(r.covers("cal", "abe"));
  EXPECT_FALSE(r.covers("abe", "cal"));
  EXPECT_FALSE(r.covers("deb", "abe"));
  EXPECT_FALSE(r.covers("", "abe"));
  r.both_ways = true;
  EXPECT_TRUE(r.covers("abe", "cal"));
  EXPECT_FALSE(r.covers("abe", "ben"));
}

TEST(LinkRule, CapsApplyToTheFromHosts) {
  LinkRule r;
  EXPECT_FALSE(r.caps("abe"));  // no rate: no cap
  r.cap.rate_bps = 64e3;
  EXPECT_TRUE(r.caps("abe"));
  EXPECT_FALSE(r.caps("sim_server"));
  r.from = {"ben"};
  EXPECT_FALSE(r.caps("abe"));
  EXPECT_TRUE(r.caps("ben"));
}

TEST(Phase, OnceForADuration) {
  Phase p;
  p.start_s = 10.0;
  p.duration_s = 30.0;
  EXPECT_FALSE(p.active_at(9.99));
  EXPECT_TRUE(p.active_at(10.0));
  EXPECT_TRUE(p.active_at(39.99));
  EXPECT_FALSE(p.active_at(40.0));
  p.duration_s = 0.0;  // to the end
  EXPECT_TRUE(p.active_at(1e6));
}

TEST(Phase, RepeatsEveryPeriodUntilItsEnd) {
  Phase p;
  p.start_s = 60.0;
  p.duration_s = 2.0;
  p.period_s = 10.0;
  p.until_s = 85.0;
  EXPECT_TRUE(p.active_at(60.5));
  EXPECT_FALSE(p.active_at(62.0));
  EXPECT_TRUE(p.active_at(71.9));
  EXPECT_DOUBLE_EQ(p.activation_start(71.9), 70.0);
  EXPECT_TRUE(p.active_at(80.1));   // the repeat at 80 starts before 85
  EXPECT_FALSE(p.active_at(90.5));  // the one at 90 does not
}

TEST(LossModel, MeanLossOfGilbertElliottIsTheStationaryMix) {
  LossModel m;
  m.kind = LossModel::Kind::kGilbertElliott;
  m.p_good_to_bad = 0.1;
  m.p_bad_to_good = 0.3;
  m.loss_good = 0.0;
  m.loss_bad = 1.0;
  EXPECT_DOUBLE_EQ(m.mean_loss(), 0.25);
}

Scenario one_rule(const LinkRule& r) {
  Scenario s;
  s.source = "x.pbtxt";
  Phase p;
  p.line = 3;
  p.rules.push_back(r);
  s.phases.push_back(p);
  return s;
}

TEST(ScenarioValidate, NamesTheFileLineKeyAndValue) {
  LinkRule r;
  r.line = 7;
  r.duplicate_p = 1.5;
  try {
    one_rule(r).validate();
    FAIL() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_STREQ(e.what(), "x.pbtxt:7: phase[0].link[0].duplicate = 1.5: must be in [0, 1]");
  }
}

TEST(ScenarioValidate, RejectsEachBadValue) {
  LinkRule jitter;
  jitter.delay.delay_s = 0.1;
  jitter.delay.jitter_s = 0.2;
  EXPECT_THROW(one_rule(jitter).validate(), ConfigError);
  LinkRule reorder;
  reorder.delay.delay_s = 0.1;
  reorder.delay.reorder = true;
  EXPECT_THROW(one_rule(reorder).validate(), ConfigError);
  LinkRule cap_to;
  cap_to.cap.rate_bps = 1e3;
  cap_to.to = {"abe"};
  EXPECT_THROW(one_rule(cap_to).validate(), ConfigError);
  LinkRule shared;
  shared.cap.rate_bps = 1e3;
  shared.cap.shared = true;
  EXPECT_THROW(one_rule(shared).validate(), ConfigError);
  LinkRule sim;
  sim.cut = true;
  sim.to = {"sim_server"};
  EXPECT_THROW(one_rule(sim).validate(), ConfigError);
  LinkRule stuck;
  stuck.loss.kind = LossModel::Kind::kGilbertElliott;
  stuck.loss.p_bad_to_good = 0.0;
  EXPECT_THROW(one_rule(stuck).validate(), ConfigError);

  LinkRule ok;
  ok.cut = true;
  Scenario s = one_rule(ok);
  s.phases[0].period_s = 10.0;
  s.phases[0].duration_s = 10.0;  // as long as its period: never ends
  EXPECT_THROW(s.validate(), ConfigError);
  s.phases[0].duration_s = 2.0;
  EXPECT_NO_THROW(s.validate());
  s.phases[0].start_s = 5.0;
  s.phases[0].until_s = 5.0;
  EXPECT_THROW(s.validate(), ConfigError);
}

}  // namespace
}  // namespace convoy::network
