// ConvoyBaseline: its speed bands, the speed objective shaped by them, its formation hold, and
// its markers (passive, handed on, active).
#include "convoy/behaviours/convoy_baseline.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "behaviour_scene.h"
#include "convoy/common/validation.h"
#include "convoy/helm/decision_domain.h"
#include "convoy/helm/helm.h"

namespace convoy::behaviours {
namespace {

TEST(BaselineSpeed, Bands) {
  const BaselineParams p;                                 // 1, 6.5, 7, 10, 45 m; lag delta 0.75
  EXPECT_EQ(baseline_speed_mps(p, 1.2, 20.0, 0.5), 0.0);  // contact full stop
  EXPECT_NEAR(baseline_speed_mps(p, 1.2, 3.75, 3.0), 1.2 * 2.75 / 5.5, 1e-12);   // slower
  EXPECT_EQ(baseline_speed_mps(p, 1.2, 8.0, 8.0), 1.2);                          // lead speed
  EXPECT_NEAR(baseline_speed_mps(p, 1.0, 27.5, 20.0), 1.0 + 0.75 * 0.5, 1e-12);  // lagging
  EXPECT_EQ(baseline_speed_mps(p, 1.2, 60.0, 50.0), 1.5);  // 1.95 clamped to max 1.5
}

TEST(ConvoyBaseline, HoldsUntilTheTargetLeavesItsFirstMarker) {
  BhvConvoyBaseline bhv("baseline", "me", BaselineParams{});
  bhv.make_follower("lead");
  Scene s;
  s.contacts = {{"lead", 0.0, 10.0, 0.0, 1.0, 0.0}};
  ASSERT_TRUE(s.at(bhv, 0.0, 0.0, 0.0, 0.0, 0.0).has_objective);
  EXPECT_EQ(bhv.follow_state().desired_speed_mps, 0.0);  // one marker, target 10 m away
  s.contacts[0] = {"lead", 0.0, 14.0, 0.0, 1.0, 4.0};    // moved 4 m: a second marker
  s.at(bhv, 4.0, 0.0, 0.0, 0.0, 0.0);
  EXPECT_EQ(bhv.marker_count(), 2u);
  EXPECT_GT(bhv.follow_state().desired_speed_mps, 0.0);
}

TEST(BaselineSpeed, BandsAsTheAuthorsCorrectionModes) {
  const BaselineParams p;  // 1, 6.5, 7, 10, 45 m
  EXPECT_EQ(baseline_band(p, 20.0, 0.5), BaselineBand::kFullStop);
  EXPECT_EQ(baseline_band(p, 5.0, 5.0), BaselineBand::kClose);
  EXPECT_EQ(baseline_band(p, 6.8, 6.8), BaselineBand::kIdealClose);
  EXPECT_EQ(baseline_band(p, 10.0, 9.0), BaselineBand::kIdealFar);
  EXPECT_EQ(baseline_band(p, 10.5, 9.0), BaselineBand::kFar);
  EXPECT_EQ(baseline_band(p, 45.5, 40.0), BaselineBand::kFullLag);
}

TEST(BaselineSpeed, ObjectivePeaksAtTheDesiredSpeedAndLeansTheWayTheBandCorrects) {
  const auto far = baseline_speed_utility(1.25, BaselineBand::kFar);
  const auto top = static_cast<std::size_t>(helm::kSpeedCount - 1);
  EXPECT_FLOAT_EQ(far[0], 0.0f);
  EXPECT_FLOAT_EQ(far[top], 50.0f);
  EXPECT_NEAR(far[12], 100.0 - 100.0 * 0.05 / 1.25, 1e-4);  // 1.2 m/s
  EXPECT_NEAR(far[13], 100.0 - 50.0 * 0.05 / 0.75, 1e-4);   // 1.3 m/s
  EXPECT_GT(far[13], far[12]);  // both 0.05 m/s off the peak: the faster side falls less
  const auto close = baseline_speed_utility(0.6, BaselineBand::kClose);
  EXPECT_FLOAT_EQ(close[0], 50.0f);
  EXPECT_FLOAT_EQ(close[6], 100.0f);
  EXPECT_FLOAT_EQ(close[top], 0.0f);
  EXPECT_EQ(baseline_speed_utility(0.4, BaselineBand::kIdealClose)[0], 25.0f);
  EXPECT_EQ(baseline_speed_utility(1.2, BaselineBand::kIdealFar)[top], 25.0f);
  EXPECT_EQ(baseline_speed_utility(1.2, BaselineBand::kFullLag)[top], 75.0f);
  // A stop: the peak at 0 and nothing raised.
  const auto stop = baseline_speed_utility(0.0, BaselineBand::kFullStop);
  EXPECT_FLOAT_EQ(stop[0], 100.0f);
  EXPECT_FLOAT_EQ(stop[top], 0.0f);
  EXPECT_TRUE(std::is_sorted(stop.rbegin(), stop.rend()));
}

TEST(ConvoyBaseline, AFollowerJustBeyondTheFasterRangeGetsTheSpeedItAsksFor) {
  // 11 m behind along the trail: lead + 0.75 * 1 / 35 = 1.221 m/s. On the helm's 0.1 m/s grid
  // alone that is 1.2, the target's own speed, and nothing closes the gap from 10 to 12.3 m;
  // with speed between steps the helm gives what the behaviour asks.
  BhvConvoyBaseline* bhv = nullptr;
  helm::Helm helm;
  bhv = helm.add(std::make_unique<BhvConvoyBaseline>("baseline", "me", BaselineParams{}));
  helm.set_speed_between_steps(true);
  bhv->make_follower("lead");
  std::vector<helm::Contact> contacts;
  helm::HelmContext ctx;
  ctx.contacts = &contacts;
  // The target drove north from (0, 0) at 1.2 m/s; we are at (0, -1), heading north.
  double decided = 0.0;
  for (int i = 0; i <= 20; ++i) {
    const double t = 0.5 * i;
    contacts = {{"lead", 0.0, 1.2 * t, 0.0, 1.2, t}};
    ctx.time_s = t;
    ctx.nav = {0.0, 1.2 * t - 11.0, 0.0, 1.2, 0.0, t};
    decided = helm.tick(ctx).speed_mps;
  }
  ASSERT_EQ(bhv->follow_state().valid, true);
  EXPECT_NEAR(bhv->follow_state().range_along_m, 11.0, 0.5);
  EXPECT_GT(decided, 1.205);
  EXPECT_NEAR(decided, bhv->follow_state().desired_speed_mps, 0.01);
}

fleet::TrajectoryPoint marker_from(const std::string& sender, std::uint64_t seq, double x,
                                   double y) {
  fleet::TrajectoryPoint m;
  m.sender = sender;
  m.recipient = "me";
  m.seq = seq;
  m.x_m = x;
  m.y_m = y;
  return m;
}

TEST(ConvoyBaseline, DropsItsPassiveMarkersOneMetreAsternOfTheTarget) {
  BhvConvoyBaseline bhv("baseline", "me", BaselineParams{});
  bhv.make_follower("lead");
  Scene s;
  s.contacts = {{"lead", 0.0, 20.0, 0.0, 1.0, 0.0}};  // heading north
  s.at(bhv, 0.0, 0.0, 0.0, 0.0, 0.0);
  s.contacts[0] = {"lead", 0.0, 24.0, 0.0, 1.0, 4.0};
  s.at(bhv, 4.0, 0.0, 0.0, 0.0, 0.0);
  ASSERT_EQ(bhv.marker_count(), 2u);
  // Markers at y = 19 and 23: convoy range 19 + 4 + 1 = 24, the distance to the target.
  EXPECT_NEAR(bhv.follow_state().range_along_m, 24.0, 1e-9);
  EXPECT_FALSE(bhv.active());
}

TEST(ConvoyBaseline, HandsEachMarkerItRemovesToItsFollower) {
  BhvConvoyBaseline bhv("baseline", "me", BaselineParams{});
  bhv.make_follower("lead");
  bhv.set_follower("next");
  Scene s;
  s.contacts = {{"lead", 0.0, 8.0, 0.0, 1.0, 0.0}};
  s.at(bhv, 0.0, 0.0, 0.0, 0.0, 0.0);  // a marker at y = 7
  EXPECT_TRUE(bhv.take_outgoing().empty());
  s.contacts[0] = {"lead", 0.0, 12.0, 0.0, 1.0, 4.0};  // a second at y = 11
  s.at(bhv, 4.0, 0.0, 5.0, 0.0, 1.0);                  // 2 m from the first: captured
  const auto out = bhv.take_outgoing();
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(out[0].sender, "me");
  EXPECT_EQ(out[0].recipient, "next");
  EXPECT_NEAR(out[0].y_m, 7.0, 1e-9);
  EXPECT_EQ(out[0].speed_mps, 0.0);  // positions only
  EXPECT_DOUBLE_EQ(out[0].seed_time_s, 4.0);
  EXPECT_TRUE(bhv.take_outgoing().empty());
}

TEST(ConvoyBaseline, AFollowerOfAFollowerBuildsItsTailFromTheMarkersItsTargetHit) {
  BhvConvoyBaseline bhv("baseline", "me", BaselineParams{});
  bhv.make_follower("mid");
  Scene s;
  s.contacts = {{"mid", 0.0, 20.0, 0.0, 1.0, 0.0}};
  s.at(bhv, 0.0, 0.0, 0.0, 0.0, 0.0);
  ASSERT_EQ(bhv.marker_count(), 1u);  // passive, 1 m astern of mid
  EXPECT_FALSE(bhv.receive_marker(marker_from("other", 0, 0.0, 5.0)));  // not the target
  fleet::TrajectoryPoint to_other = marker_from("mid", 0, 0.0, 5.0);
  to_other.recipient = "other";
  EXPECT_FALSE(bhv.receive_marker(to_other));
  EXPECT_TRUE(bhv.receive_marker(marker_from("mid", 0, 0.0, 17.0)));
  EXPECT_TRUE(bhv.receive_marker(marker_from("mid", 1, 0.0, 20.0)));
  EXPECT_TRUE(bhv.receive_marker(marker_from("mid", 2, 0.0, 23.0)));   // hit, still 3 m ahead
  EXPECT_FALSE(bhv.receive_marker(marker_from("mid", 1, 0.0, 20.0)));  // resent
  s.contacts[0] = {"mid", 0.0, 20.0, 0.0, 1.0, 1.0};
  s.at(bhv, 1.0, 0.0, 10.0, 0.0, 1.0);
  EXPECT_TRUE(bhv.active());
  EXPECT_EQ(bhv.marker_count(), 3u);  // the passive marker gave way
  // 7 to the aft marker, 6 along the markers, and the least distance from one to mid (0):
  // 13 m, though mid is 10 m ahead. The one ahead of mid is taken as if it were astern.
  EXPECT_NEAR(bhv.follow_state().range_along_m, 13.0, 1e-9);
}

TEST(ConvoyBaseline, AnActiveTailEmptiedByItsLengthGoesBackToPassiveMarkers) {
  BhvConvoyBaseline bhv("baseline", "me", BaselineParams{});
  bhv.make_follower("mid");
  Scene s;
  s.contacts = {{"mid", 0.0, 10.0, 0.0, 1.0, 0.0}};
  s.at(bhv, 0.0, 0.0, -30.0, 0.0, 0.0);
  ASSERT_TRUE(bhv.receive_marker(marker_from("mid", 0, 0.0, 9.0)));
  s.at(bhv, 0.5, 0.0, -30.0, 0.0, 0.0);
  EXPECT_TRUE(bhv.active());
  // mid stops hitting markers and drives on: the tail grows past 10 m and empties.
  s.contacts[0] = {"mid", 0.0, 30.0, 0.0, 1.0, 20.0};
  s.at(bhv, 20.0, 0.0, -30.0, 0.0, 0.0);
  EXPECT_FALSE(bhv.active());
  ASSERT_EQ(bhv.marker_count(), 1u);
  EXPECT_NEAR(bhv.follow_state().range_along_m, 60.0, 1e-9);  // 59 to 1 m astern of mid, + 1
}

TEST(ConvoyBaseline, WithoutActiveConvoyingEveryFollowerDropsItsOwnMarkers) {
  BaselineParams p;
  p.active_convoying = false;  // the authors' default and the paper's Table I
  BhvConvoyBaseline bhv("baseline", "me", p);
  bhv.make_follower("mid");
  bhv.set_follower("next");
  EXPECT_FALSE(bhv.receive_marker(marker_from("mid", 0, 0.0, 5.0)));
  Scene s;
  s.contacts = {{"mid", 0.0, 8.0, 0.0, 1.0, 0.0}};
  s.at(bhv, 0.0, 0.0, 0.0, 0.0, 0.0);
  s.contacts[0] = {"mid", 0.0, 12.0, 0.0, 1.0, 4.0};
  s.at(bhv, 4.0, 0.0, 5.0, 0.0, 1.0);
  EXPECT_FALSE(bhv.active());
  EXPECT_TRUE(bhv.take_outgoing().empty());
}

TEST(BaselineParamsTest, MarkersMustBeCloserThanTheTailIsLong) {
  BaselineParams p;
  p.inter_mark_range_m = 10.0;
  EXPECT_THROW(p.validate(), ConfigError);
}

}  // namespace
}  // namespace convoy::behaviours
