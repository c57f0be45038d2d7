// The ConvoyPD behaviour in both modes.
#include "convoy/behaviours/convoy_pd.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "behaviour_scene.h"

namespace convoy::behaviours {
namespace {

fleet::TrajectoryPoint point(std::uint64_t seq, double x, double y, double speed = 1.2) {
  fleet::TrajectoryPoint p;
  p.sender = "lead";
  p.recipient = "me";
  p.seq = seq;
  p.x_m = x;
  p.y_m = y;
  p.speed_mps = speed;
  return p;
}

TEST(ConvoyPdLeader, SeedsAPointPerSpacingWithTheLeadersState) {
  BhvConvoyPd bhv("convoy", "lead", ConvoyPdParams{});  // spacing 1 m
  bhv.make_leader(7);
  Scene s;
  for (int i = 0; i <= 50; ++i) {  // north at 1 m/s for 5 s, 10 Hz
    s.ctx.nav.yaw_rate_degps = 2.0;
    s.ctx.time_s = 0.1 * i;
    s.ctx.nav.x_m = 0.0;
    s.ctx.nav.y_m = 0.1 * i;
    s.ctx.nav.heading_deg = 0.0;
    s.ctx.nav.speed_mps = 1.0;
    EXPECT_FALSE(bhv.tick(s.ctx, s.grid).has_objective);  // the leader stays passive
  }
  bhv.set_follower("f1");
  const auto out = bhv.take_outgoing();
  ASSERT_GE(out.size(), 5u);  // at y = 0, then about every 1 m
  ASSERT_LE(out.size(), 6u);
  for (std::size_t i = 0; i < out.size(); ++i) {
    EXPECT_EQ(out[i].seq, i);
    EXPECT_EQ(out[i].convoy_id, 7u);
    EXPECT_EQ(out[i].sender, "lead");
    EXPECT_EQ(out[i].recipient, "f1");
    EXPECT_DOUBLE_EQ(out[i].speed_mps, 1.0);
    if (i > 0) {
      EXPECT_NEAR(out[i].y_m - out[i - 1].y_m, 1.0, 0.11);
    }
  }
  // Turn rate low-passed with tau = 10 s: after ~t s, 2 (1 - e^(-t/10)).
  const auto& last = out.back();
  EXPECT_NEAR(last.turn_rate_degps, 2.0 * (1.0 - std::exp(-last.seed_time_s / 10.0)), 0.02);
}

TEST(ConvoyPdLeader, ANewFollowerGetsTheRecentTrailAgain) {
  // The follower f1 was lost: f2, behind it, must get the trail f1 had been given.
  BhvConvoyPd bhv("convoy", "lead", ConvoyPdParams{});
  bhv.make_leader(1);
  bhv.set_follower("f1");
  Scene s;
  for (int i = 0; i <= 50; ++i) s.at(bhv, 0.1 * i, 0.0, 0.1 * i, 0.0, 1.0);
  const auto first = bhv.take_outgoing();
  ASSERT_GE(first.size(), 5u);
  bhv.set_follower("f2");
  const auto again = bhv.take_outgoing();
  ASSERT_EQ(again.size(), first.size());
  for (std::size_t i = 0; i < again.size(); ++i) {
    EXPECT_EQ(again[i].seq, first[i].seq);
    EXPECT_EQ(again[i].recipient, "f2");
  }
}

TEST(ConvoyPdLeader, AFollowerTakingTheLeadNumbersOnFromThePointsItHad) {
  // Its followers' queues hold the old leader's numbers: points numbered below would be
  // dropped as old.
  BhvConvoyPd bhv("convoy", "me", ConvoyPdParams{});
  bhv.make_follower("lead", 1);
  bhv.receive_point(point(240, 0.0, 10.0));
  bhv.receive_point(point(241, 0.0, 11.0));
  bhv.make_leader(2);
  bhv.set_follower("f1");
  Scene s;
  s.at(bhv, 0.0, 0.0, 0.0, 0.0, 1.0);
  const auto out = bhv.take_outgoing();
  ASSERT_FALSE(out.empty());
  EXPECT_EQ(out.back().seq, 242u);
  EXPECT_EQ(out.back().convoy_id, 2u);
}

// The leader's wait: wait_gain x (lag - wait_lag_m), at most wait_max_slowdown_mps, for the
// worst of the stragglers named (fresh errors only); nothing for anyone else or a follower.
TEST(ConvoyPdLeader, WaitsForTheWorstNamedStragglerOnly) {
  ConvoyPdParams p;
  p.wait_lag_m = 2.0;
  p.wait_gain = 0.1;
  p.wait_max_slowdown_mps = 0.6;
  BhvConvoyPd bhv("convoy", "lead", p);
  bhv.receive_neighbour_error({"f1", 1, 5.0, 0.0, 10.0});
  bhv.receive_neighbour_error({"f2", 2, 20.0, 0.0, 10.0});
  EXPECT_EQ(bhv.wait_slowdown_mps({"f1"}, 10.0), 0.0);  // not the leader yet
  bhv.make_leader(1);
  EXPECT_NEAR(bhv.wait_slowdown_mps({"f1"}, 10.0), 0.3, 1e-12);
  EXPECT_NEAR(bhv.wait_slowdown_mps({"f1", "f2"}, 10.0), 0.6, 1e-12);  // capped
  EXPECT_EQ(bhv.wait_slowdown_mps({}, 10.0), 0.0);
  EXPECT_EQ(bhv.wait_slowdown_mps({"f9"}, 10.0), 0.0);  // never heard
  // Older than neighbour_timeout_s: not counted.
  EXPECT_EQ(bhv.wait_slowdown_mps({"f1", "f2"}, 10.0 + p.neighbour_timeout_s + 0.1), 0.0);
  EXPECT_EQ(bhv.range_error_of("f2", 11.0).value_or(-1.0), 20.0);
  EXPECT_FALSE(bhv.range_error_of("f2", 20.0).has_value());
}

TEST(ConvoyPdFollower, KeepsOnlyPointsFromItsTargetForItself) {
  BhvConvoyPd bhv("convoy", "me", ConvoyPdParams{});
  bhv.make_follower("lead", 1);
  bhv.receive_point(point(0, 0.0, 10.0));
  fleet::TrajectoryPoint other = point(1, 0.0, 11.0);
  other.sender = "someone";
  bhv.receive_point(other);
  fleet::TrajectoryPoint not_mine = point(2, 0.0, 12.0);
  not_mine.recipient = "you";
  bhv.receive_point(not_mine);
  EXPECT_EQ(bhv.queue().size(), 1u);
}

TEST(ConvoyPdFollower, SpeedFollowsEq2AndPoppedPointsAreForwarded) {
  ConvoyPdParams p;
  p.course_lookahead_m = 0.0;
  BhvConvoyPd bhv("convoy", "me", p);
  bhv.make_follower("lead", 1);
  bhv.set_follower("f2");
  for (std::uint64_t i = 0; i <= 20; ++i)
    bhv.receive_point(point(i, 0.0, static_cast<double>(i), 1.3));
  Scene s;
  s.contacts = {{"lead", 0.0, 22.0, 0.0, 1.2, 0.0}};
  const auto out = s.at(bhv, 0.0, 0.0, 0.0, 0.0, 1.0);
  ASSERT_TRUE(out.has_objective);
  // Points at y = 0, 1, 2 are within the 2 m capture range: popped and forwarded to f2.
  const auto forwarded = bhv.take_outgoing();
  ASSERT_EQ(forwarded.size(), 3u);
  EXPECT_EQ(forwarded[0].recipient, "f2");
  EXPECT_EQ(forwarded[0].sender, "me");
  // Range along: 3 m to (0,3), 17 m of trail, 2 m to the target: 22 m; r_e = 15 m.
  const ConvoyFollowState& f = bhv.follow_state();
  EXPECT_NEAR(f.range_along_m, 22.0, 1e-9);
  EXPECT_NEAR(f.range_error_m, 15.0, 1e-9);
  EXPECT_NEAR(f.speed_error_mps, 0.3, 1e-12);
  // u_n + kp1 r_e + kd1 u_e = 1.2 + 1.5 + 0.03, clamped to max 1.5.
  EXPECT_DOUBLE_EQ(f.desired_speed_mps, 1.5);
  EXPECT_NEAR(f.desired_course_deg, 0.0, 1e-9);
}

TEST(ConvoyPdFollower, StopsForATargetCloseAheadButNotForOneCloseBehind) {
  // The target's trail runs north from us, loops round and comes back south 2 m to the east,
  // ending at the target, 2.2 m away in a straight line but some 60 m along the trail. Ahead
  // of the bow, going on would close in on it: speed 0. Behind (the convoy still forming),
  // stopping would only block its way: the speed law decides.
  auto speed_with_target_at = [](double x_m, double y_m) {
    ConvoyPdParams p;
    p.course_lookahead_m = 0.0;
    BhvConvoyPd bhv("convoy", "me", p);
    bhv.make_follower("lead", 1);
    std::uint64_t seq = 0;
    for (int y = -10; y <= 20; ++y) bhv.receive_point(point(seq++, 0.0, y, 1.2));
    bhv.receive_point(point(seq++, 1.0, 21.0, 1.2));
    for (int y = 20; y >= static_cast<int>(y_m); --y) bhv.receive_point(point(seq++, x_m, y, 1.2));
    Scene s;
    s.contacts = {{"lead", x_m, y_m, 180.0, 1.2, 0.0}};
    s.at(bhv, 0.0, 0.0, -10.0, 0.0, 1.0);
    EXPECT_GT(bhv.follow_state().range_along_m, p.full_stop_range_m) << x_m << "," << y_m;
    return bhv.follow_state().desired_speed_mps;
  };
  EXPECT_DOUBLE_EQ(speed_with_target_at(2.0, -9.0), 0.0);
  EXPECT_GT(speed_with_target_at(2.0, -11.0), 0.5);
}

TEST(ConvoyPdFollower, LookaheadBeyondTheQueueSteersOnTheExtendedTrail) {
  ConvoyPdParams p;
  p.course_lookahead_m = 10.0;
  p.course_extension_chord_m = 2.0;
  BhvConvoyPd bhv("convoy", "me", p);
  bhv.make_follower("lead", 1);
  // Trail along x = 3 from y = 3 to y = 6 (the target just beyond); the follower at the
  // origin, 3 m off it, sees no point 10 m away.
  for (std::uint64_t i = 0; i <= 3; ++i)
    bhv.receive_point(point(i, 3.0, 3.0 + static_cast<double>(i)));
  Scene s;
  s.contacts = {{"lead", 3.0, 7.0, 0.0, 1.2, 0.0}};
  ASSERT_TRUE(s.at(bhv, 0.0, 0.0, 0.0, 0.0, 1.2).has_objective);
  // Aim on the extension x = 3 at 10 m range: (3, sqrt(91)).
  EXPECT_NEAR(bhv.follow_state().desired_course_deg,
              std::atan2(3.0, std::sqrt(91.0)) * 180.0 / 3.14159265358979323846, 1e-9);

  p.course_extension_chord_m = 0.0;  // off: steer at the newest point, (3, 6)
  BhvConvoyPd plain("convoy", "me", p);
  plain.make_follower("lead", 1);
  for (std::uint64_t i = 0; i <= 3; ++i)
    plain.receive_point(point(i, 3.0, 3.0 + static_cast<double>(i)));
  ASSERT_TRUE(s.at(plain, 0.0, 0.0, 0.0, 0.0, 1.2).has_objective);
  EXPECT_NEAR(plain.follow_state().desired_course_deg,
              std::atan2(3.0, 6.0) * 180.0 / 3.14159265358979323846, 1e-9);
}

TEST(ConvoyPdFollower, TurningRoundToJoinAimsWhereTheTrailWillHaveGrown) {
  constexpr double kDeg = 180.0 / 3.14159265358979323846;
  // One queued point at (5, -20), seeded heading west; the target 35 m further west along
  // it. The follower at the origin faces north: the point is 166 deg off, to starboard.
  auto run = [](double lead_cap_m, double heading_deg, double target_x_m) {
    ConvoyPdParams p;  // max 1.5 m/s, u_n 1.2: k = 1.25
    p.join_turn_lead_m = lead_cap_m;
    BhvConvoyPd bhv("convoy", "me", p);
    bhv.make_follower("lead", 1);
    fleet::TrajectoryPoint pt = point(1, 5.0, -20.0);
    pt.heading_deg = 270.0;
    bhv.receive_point(pt);
    Scene s;
    s.contacts = {{"lead", target_x_m, -20.0, 270.0, 1.2, 0.0}};
    EXPECT_TRUE(s.at(bhv, 0.0, 0.0, 0.0, heading_deg, 0.0).has_objective);
    return bhv.follow_state();
  };
  const double at_point = std::atan2(5.0, -20.0) * kDeg;  // 166 deg
  // The lead d solves |(5 - d, -20)| = 1.25 d: d = 20. Capped at 12: aim (-7, -20), to port.
  EXPECT_NEAR(run(12.0, 0.0, -30.0).desired_course_deg, 360.0 + std::atan2(-7.0, -20.0) * kDeg,
              1e-9);
  EXPECT_NEAR(run(30.0, 0.0, -30.0).desired_course_deg, 360.0 + std::atan2(-15.0, -20.0) * kDeg,
              1e-9);
  EXPECT_GT(run(30.0, 0.0, -30.0).range_along_m, 27.0);
  // Off; or not turning round (heading 150: the point is 16 deg off); or not lagging beyond
  // r_d + max lag (the target 3 m past the point): steer at the point.
  EXPECT_NEAR(run(0.0, 0.0, -30.0).desired_course_deg, at_point, 1e-9);
  EXPECT_NEAR(run(12.0, 150.0, -30.0).desired_course_deg, at_point, 1e-9);
  EXPECT_LT(run(12.0, 0.0, 2.0).range_along_m, 27.0);
  EXPECT_NEAR(run(12.0, 0.0, 2.0).desired_course_deg, at_point, 1e-9);
}

TEST(ConvoyPdFollower, EmptyQueueHoldsNearTheTargetAndClosesFromAfar) {
  ConvoyPdParams p;  // hold within 14 m, else half the nominal speed
  BhvConvoyPd bhv("convoy", "me", p);
  bhv.make_follower("lead", 1);
  Scene s;
  s.contacts = {{"lead", 10.0, 0.0, 0.0, 1.0, 0.0}};
  ASSERT_TRUE(s.at(bhv, 0.0, 0.0, 0.0, 0.0, 0.0).has_objective);
  EXPECT_EQ(bhv.follow_state().desired_speed_mps, 0.0);
  EXPECT_TRUE(bhv.follow_state().holding);
  EXPECT_NEAR(bhv.follow_state().desired_course_deg, 90.0, 1e-9);  // faces the target
  s.contacts[0].x_m = 30.0;
  s.at(bhv, 0.1, 0.0, 0.0, 0.0, 0.0);
  EXPECT_DOUBLE_EQ(bhv.follow_state().desired_speed_mps, 0.5 * 1.2);
  EXPECT_FALSE(bhv.follow_state().holding);
  EXPECT_NEAR(bhv.follow_state().desired_course_deg, 90.0, 1e-9);
}

TEST(ConvoyPdFollower, StaleNeighbourErrorsAreIgnored) {
  ConvoyPdParams p;
  p.coupling = true;
  p.course_lookahead_m = 0.0;
  p.ideal_range_m = 20.0;  // range 14 m: r_e = -6, so u_d = 0.6 - coupling, unclamped
  p.empty_queue_hold_range_m = 20.0;
  BhvConvoyPd bhv("convoy", "me", p);
  bhv.make_follower("lead", 1);
  for (std::uint64_t i = 0; i <= 10; ++i)
    bhv.receive_point(point(i, 0.0, 3.0 + static_cast<double>(i), 1.2));
  Scene s;
  s.contacts = {{"lead", 0.0, 14.0, 0.0, 1.2, 0.0}};
  bhv.receive_neighbour_error({"f2", 2, 4.0, 0.0, 0.0});
  s.at(bhv, 1.0, 0.0, 0.0, 0.0, 1.2);
  const double coupled = bhv.follow_state().desired_speed_mps;
  s.at(bhv, 10.0, 0.0, 0.0, 0.0, 1.2);  // the error is now 10 s old (timeout 3 s)
  const double uncoupled = bhv.follow_state().desired_speed_mps;
  EXPECT_NEAR(uncoupled - coupled, 0.05 * 4.0, 1e-9);
  // The follower's own report goes out at most once per period.
  EXPECT_TRUE(bhv.take_error_report(10.0).has_value());
  EXPECT_FALSE(bhv.take_error_report(10.2).has_value());
  EXPECT_TRUE(bhv.take_error_report(10.6).has_value());
}

}  // namespace
}  // namespace convoy::behaviours
