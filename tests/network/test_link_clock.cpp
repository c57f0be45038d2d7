#include "convoy/network/link_clock.h"

#include <gtest/gtest.h>

namespace convoy::network {
namespace {

TEST(LinkClock, BeforeTheSimClockSimTimeIsZeroAndLinkTimeIsWallTime) {
  LinkClock c;
  EXPECT_DOUBLE_EQ(c.sim_s(100.0), 0.0);
  EXPECT_DOUBLE_EQ(c.link_s(100.0), 0.0);
  EXPECT_DOUBLE_EQ(c.link_s(102.5), 2.5);
  EXPECT_DOUBLE_EQ(c.to_wall_s(1.0), 1.0);
}

TEST(LinkClock, SimTimeMovesOnAtTheWarpForAtMostOneWallSecond) {
  LinkClock c;
  c.update(50.0, 10.0, 200.0);
  EXPECT_DOUBLE_EQ(c.sim_s(200.0), 50.0);
  EXPECT_DOUBLE_EQ(c.sim_s(200.5), 55.0);
  EXPECT_DOUBLE_EQ(c.sim_s(205.0), 60.0);  // a stopped sim server stops the phases
  EXPECT_DOUBLE_EQ(c.to_wall_s(1.0), 0.1);
}

TEST(LinkClock, LinkTimeRunsAtEachWarpInTurnAndNeverGoesBack) {
  LinkClock c;
  c.link_s(0.0);
  c.update(0.0, 10.0, 1.0);  // 1 s at warp 1 before the clock
  EXPECT_DOUBLE_EQ(c.link_s(2.0), 11.0);
  c.update(20.0, 2.0, 2.0);
  EXPECT_DOUBLE_EQ(c.link_s(3.0), 13.0);
  EXPECT_DOUBLE_EQ(c.link_s(2.5), 13.0);
}

TEST(LinkClock, IgnoresAbsurdSamples) {
  LinkClock c;
  c.update(5.0, 0.0, 1.0);
  c.update(5.0, -1.0, 1.0);
  EXPECT_DOUBLE_EQ(c.warp(), 1.0);
  EXPECT_DOUBLE_EQ(c.sim_s(1.0), 0.0);
}

}  // namespace
}  // namespace convoy::network
