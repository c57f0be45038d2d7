#include "convoy/agent/avoidance_exemptions.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <limits>
#include <map>
#include <string>
#include <vector>

namespace convoy::agent {
namespace {

helm::Contact at(const std::string& name, double x_m, double y_m, double heading_deg = 0.0) {
  helm::Contact c;
  c.name = name;
  c.x_m = x_m;
  c.y_m = y_m;
  c.heading_deg = heading_deg;
  c.speed_mps = 1.2;
  return c;
}

using Contacts = std::map<std::string, helm::Contact>;

void put(Contacts& contacts, const helm::Contact& c) {
  contacts[c.name] = c;
}

// A column heading north at 7 m spacing: a leads, then b (our target), c (us), d (our
// follower), e.
ExemptionContext column() {
  ExemptionContext ctx;
  ctx.chain = {"a", "b", "c", "d", "e"};
  ctx.self = std::string("c");
  ctx.target = std::string("b");
  ctx.follower = std::string("d");
  ctx.on_trail = true;
  ctx.min_range_m = 3.0;
  return ctx;
}

Contacts column_contacts() {
  Contacts c;
  for (const auto& k :
       {at("a", 0.0, 14.0), at("b", 0.0, 7.0), at("d", 0.0, -7.0), at("e", 0.0, -14.0)}) {
    put(c, k);
  }
  return c;
}

std::vector<std::string> sorted(std::vector<std::string> v) {
  std::sort(v.begin(), v.end());
  return v;
}

TEST(AvoidanceExemptions, AColumnInChainOrderIsLeftToTheConvoy) {
  EXPECT_EQ(sorted(avoidance_exemptions(column(), column_contacts())),
            (std::vector<std::string>{"a", "b", "d", "e"}));
  // A little off the line and off our heading is still in line.
  Contacts c = column_contacts();
  put(c, at("a", 6.0, 13.0, 30.0));
  put(c, at("e", -5.0, -13.0, -30.0));
  EXPECT_EQ(sorted(avoidance_exemptions(column(), c)),
            (std::vector<std::string>{"a", "b", "d", "e"}));
}

TEST(AvoidanceExemptions, OnlyTheTargetAndTheFollowerAsternWithoutTheRuleOrOffTheTrail) {
  ExemptionContext ctx = column();
  ctx.leave_column = false;
  EXPECT_EQ(sorted(avoidance_exemptions(ctx, column_contacts())),
            (std::vector<std::string>{"b", "d"}));
  ctx = column();
  ctx.on_trail = false;  // still joining: the rest of the chain is avoided as anyone else
  EXPECT_EQ(sorted(avoidance_exemptions(ctx, column_contacts())),
            (std::vector<std::string>{"b", "d"}));
  ctx = column();
  ctx.chain = {"a", "b"};  // we are not in the chain we know
  EXPECT_EQ(sorted(avoidance_exemptions(ctx, column_contacts())),
            (std::vector<std::string>{"b", "d"}));
}

TEST(AvoidanceExemptions, OutOfOrderAbeamOtherWayCloseOrUnknownIsAvoided) {
  const auto listed = [](const Contacts& c, const std::string& name) {
    const auto v = avoidance_exemptions(column(), c);
    return std::find(v.begin(), v.end(), name) != v.end();
  };
  Contacts c = column_contacts();
  put(c, at("e", 0.0, 21.0));  // behind us in the chain but ahead on the water
  EXPECT_FALSE(listed(c, "e"));
  put(c, at("a", 0.0, -21.0));  // ahead in the chain but astern
  EXPECT_FALSE(listed(c, "a"));
  c = column_contacts();
  put(c, at("a", 12.0, 2.0));  // abeam
  EXPECT_FALSE(listed(c, "a"));
  put(c, at("a", 0.0, 14.0, 180.0));  // dead ahead, coming the other way
  EXPECT_FALSE(listed(c, "a"));
  put(c, at("a", 0.0, 14.0, 60.0));  // crossing
  EXPECT_FALSE(listed(c, "a"));
  c = column_contacts();
  put(c, at("e", 0.5, -2.5));  // in line but closer than min_range_m
  EXPECT_FALSE(listed(c, "e"));
  put(c, at("d", 0.5, -2.5));  // so is the follower
  EXPECT_FALSE(listed(c, "d"));
  c = column_contacts();
  put(c, at("d", 0.0, 7.5));  // the follower ahead of us (the convoy still forming)
  EXPECT_FALSE(listed(c, "d"));
  c = column_contacts();
  put(c, at("x", 0.0, 21.0));  // in line, not in the chain
  EXPECT_FALSE(listed(c, "x"));
  put(c, at("e", 0.0, -14.0, std::numeric_limits<double>::quiet_NaN()));
  EXPECT_FALSE(listed(c, "e"));
}

TEST(AvoidanceExemptions, TheTargetIsListedWhereverItIsAndOnlyOnce) {
  Contacts c = column_contacts();
  put(c, at("b", 1.0, 1.0, 90.0));  // close and crossing: the convoy law still spaces us
  const auto v = avoidance_exemptions(column(), c);
  EXPECT_EQ(std::count(v.begin(), v.end(), "b"), 1);
  ExemptionContext ctx = column();
  EXPECT_EQ(avoidance_exemptions(ctx, {}), (std::vector<std::string>{"b"}));
  ctx.target.clear();
  EXPECT_TRUE(avoidance_exemptions(ctx, {}).empty());
}

}  // namespace
}  // namespace convoy::agent
