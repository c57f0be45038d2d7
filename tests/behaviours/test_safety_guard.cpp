#include "convoy/behaviours/safety_guard.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "convoy/common/angles.h"
#include "convoy/common/validation.h"

namespace convoy::behaviours {
namespace {

using helm::Contact;
using helm::OwnNav;

constexpr double kNan = std::numeric_limits<double>::quiet_NaN();

Contact contact(double x_m, double y_m, double heading_deg = 0.0, double speed_mps = 0.0,
                double stamp_s = 0.0) {
  return Contact{"k", x_m, y_m, heading_deg, speed_mps, stamp_s};
}

OwnNav own(double heading_deg, double speed_mps) {
  OwnNav n;
  n.heading_deg = heading_deg;
  n.speed_mps = speed_mps;
  return n;
}

TEST(SafetyGuard, LeavesTheDecisionAloneWithNobodyInReach) {
  const SafetyGuardParams p;
  const GuardResult g = guard_motion(p, 0.0, own(0.0, 1.5), 0.0, 1.7, {contact(0.0, 60.0)});
  EXPECT_DOUBLE_EQ(g.course_deg, 0.0);
  EXPECT_DOUBLE_EQ(g.speed_mps, 1.7);
  EXPECT_FALSE(g.slowed);
  EXPECT_FALSE(g.turned);
  EXPECT_TRUE(std::isinf(g.predicted_min_separation_m));
}

TEST(SafetyGuard, LeavesACourseThatPassesClearAlone) {
  // A hull 10 m north, 6 m east; driving north at 1.5 m/s passes it 6 m off.
  const SafetyGuardParams p;
  const GuardResult g = guard_motion(p, 0.0, own(0.0, 1.5), 0.0, 1.5, {contact(6.0, 10.0)});
  EXPECT_DOUBLE_EQ(g.speed_mps, 1.5);
  EXPECT_FALSE(g.slowed);
  EXPECT_NEAR(g.predicted_min_separation_m, 6.0, 0.01);  // sampled every step_s
}

TEST(SafetyGuard, SlowsForAHullStoppedAheadAndStopsShortOfIt) {
  // A hull holding still 6 m dead ahead: 1.5 m/s would hit it within the horizon; the guard
  // slows down on the same course to a speed that stays 2.5 m off.
  const SafetyGuardParams p;
  const GuardResult g = guard_motion(p, 0.0, own(0.0, 0.5), 0.0, 1.5, {contact(0.0, 6.0)});
  EXPECT_DOUBLE_EQ(g.course_deg, 0.0);
  EXPECT_LT(g.speed_mps, 1.5);
  EXPECT_TRUE(g.slowed);
  EXPECT_GE(g.predicted_min_separation_m, p.clear_distance_m);
}

TEST(SafetyGuard, TurnsWhenSlowingDownDoesNotHelp) {
  // Head on: a hull 11 m ahead comes straight at us at 1 m/s. Only a crawl keeps it off within
  // the horizon (and then it runs into us later), so the guard takes the nearest course that
  // passes clear.
  const SafetyGuardParams p;
  const GuardResult g =
      guard_motion(p, 0.0, own(0.0, 1.2), 0.0, 1.2, {contact(0.0, 11.0, 180.0, 1.0)});
  EXPECT_TRUE(g.turned);
  EXPECT_GT(g.speed_mps, p.creep_speed_mps);
  EXPECT_GE(g.predicted_min_separation_m, p.clear_distance_m);
  EXPECT_GE(std::abs(wrap_deg_180(g.course_deg)), p.course_step_deg);
  EXPECT_LT(std::abs(wrap_deg_180(g.course_deg)), 90.0);
}

TEST(SafetyGuard, AStoppedHullTooCloseAheadToTurnAwayFromMeansCreepingUpOnIt) {
  // 3 m behind a hull that holds still: a Heron cannot turn away in that room even at a
  // crawl, so the guard keeps the course at a speed that stays 2 m off.
  const SafetyGuardParams p;
  const GuardResult g = guard_motion(p, 0.0, own(0.0, 0.0), 0.0, 1.2, {contact(0.0, 3.0)});
  EXPECT_FALSE(g.turned);
  EXPECT_TRUE(g.slowed);
  EXPECT_LE(g.speed_mps, p.creep_speed_mps);
  EXPECT_GE(g.predicted_min_separation_m, p.clear_distance_m);
  // 4 m behind it there is room to turn away at a crawl.
  const GuardResult room = guard_motion(p, 0.0, own(0.0, 0.0), 0.0, 1.2, {contact(0.0, 4.0)});
  EXPECT_TRUE(room.turned);
  EXPECT_GE(room.speed_mps, p.creep_speed_mps);
  EXPECT_GE(room.predicted_min_separation_m, p.clear_distance_m);
}

TEST(SafetyGuard, DeadReckonsAContactAcrossTheBow) {
  // A contact crossing from the west at 1.5 m/s, reported 2 s ago 14 m west of the point
  // 8 m ahead: now 11 m west of it, and it crosses our track when we would be there.
  const SafetyGuardParams p;
  const std::vector<Contact> crossing = {contact(-14.0, 8.0, 90.0, 1.5, -2.0)};
  const GuardResult g = guard_motion(p, 0.0, own(0.0, 1.0), 0.0, 1.0, crossing);
  EXPECT_TRUE(g.slowed || g.turned);
  // The same contact reported too long ago is not predicted.
  const std::vector<Contact> stale = {contact(-14.0, 8.0, 90.0, 1.5, -6.0)};
  EXPECT_FALSE(guard_motion(p, 0.0, own(0.0, 1.0), 0.0, 1.0, stale).slowed);
}

TEST(SafetyGuard, AHullAlreadyCloseMayBeLeftButNotApproached) {
  // 2 m off the beam, inside the clear distance: running on in parallel keeps the range (not
  // closer) and is left alone; turning toward it is not.
  const SafetyGuardParams p;
  const std::vector<Contact> beside = {contact(2.0, 0.0, 0.0, 1.0)};
  const GuardResult parallel = guard_motion(p, 0.0, own(0.0, 1.0), 0.0, 1.0, beside);
  EXPECT_FALSE(parallel.slowed);
  EXPECT_FALSE(parallel.turned);
  const GuardResult toward = guard_motion(p, 0.0, own(0.0, 1.0), 60.0, 1.0, beside);
  EXPECT_TRUE(toward.slowed || toward.turned);
}

TEST(SafetyGuard, MayTurnAwayPastAHullCloseOffTheBow) {
  // 2 m off the bow, 45 deg to port, still: turning to starboard passes it at more than the
  // escape distance and ends farther off, so that is clear although it closes at first.
  const SafetyGuardParams p;
  const double off = 2.0 / std::sqrt(2.0);
  const GuardResult g =
      guard_motion(p, 0.0, own(0.0, 1.0), 90.0, 1.0, {contact(-off, off, 0.0, 0.0)});
  EXPECT_FALSE(g.slowed);
  EXPECT_FALSE(g.turned);
}

TEST(SafetyGuard, AHullJustOutsideTheClearDistanceDoesNotBoxAVesselIn) {
  // Seen in a DDS run: a returning vehicle stopped 2.07 m from a hull at its home, 61 deg off
  // the bow, with another 3.7 m astern. Every way out passes the near hull at 1.6-1.9 m, and
  // standing still was the only "clear" move: it stayed there for good. Within the escape
  // range a move that stays off by the (rising) escape floor and opens the range is clear.
  const SafetyGuardParams p;
  OwnNav nav = own(135.0, 0.0);
  nav.x_m = 39.37;
  nav.y_m = -4.1;
  const std::vector<Contact> homes = {contact(36.52, -1.78, 228.0), contact(38.78, -6.08, 284.0),
                                      contact(45.38, -1.86, 174.0)};
  const GuardResult g = guard_motion(p, 0.0, nav, 278.0, 1.0, homes);
  EXPECT_GT(g.speed_mps, p.creep_speed_mps);
  EXPECT_GE(g.predicted_min_separation_m, p.escape_distance_m);
}

TEST(SafetyGuard, NeverSpeedsUpOrTurnsWhenDisabled) {
  SafetyGuardParams p;
  p.enabled = false;
  const GuardResult g = guard_motion(p, 0.0, own(0.0, 1.5), 0.0, 1.5, {contact(0.0, 3.0)});
  EXPECT_DOUBLE_EQ(g.speed_mps, 1.5);
  EXPECT_FALSE(g.slowed);
}

TEST(SafetyGuard, SkipsUnusableContactsAndOwnNav) {
  const SafetyGuardParams p;
  const std::vector<Contact> bad = {contact(kNan, 3.0), contact(0.0, 3.0, 0.0, -1.0),
                                    contact(0.0, 3.0, kNan, 1.0)};
  EXPECT_FALSE(guard_motion(p, 0.0, own(0.0, 1.5), 0.0, 1.5, bad).slowed);
  OwnNav lost = own(0.0, 1.5);
  lost.x_m = kNan;
  EXPECT_DOUBLE_EQ(guard_motion(p, 0.0, lost, 0.0, 1.5, {contact(0.0, 3.0)}).speed_mps, 1.5);
}

TEST(SafetyGuard, NothingClearGivesTheLargestSeparationFound) {
  // Boxed in by four hulls 1.5 m away, still: no move under way keeps them all off, and
  // standing still keeps them where they are (without the pivot, which turns on the spot
  // looking for a way out and keeps them there too).
  SafetyGuardParams p;
  const std::vector<Contact> box = {contact(0.0, 1.5), contact(1.5, 0.0), contact(0.0, -1.5),
                                    contact(-1.5, 0.0)};
  const GuardResult spin = guard_motion(p, 0.0, own(0.0, 0.0), 0.0, 1.0, box);
  EXPECT_TRUE(spin.pivot);
  EXPECT_NEAR(spin.predicted_min_separation_m, 1.5, 0.02);
  p.pivot = false;
  const GuardResult g = guard_motion(p, 0.0, own(0.0, 0.0), 0.0, 1.0, box);
  EXPECT_DOUBLE_EQ(g.course_deg, 0.0);
  EXPECT_DOUBLE_EQ(g.speed_mps, 0.0);
  EXPECT_TRUE(g.slowed);
  EXPECT_NEAR(g.predicted_min_separation_m, 1.5, 1e-9);
  // Head on at 8 m and 2.2 m/s closing: even the best turn passes inside the clear distance,
  // but it keeps clear of a collision, as stopping in its way would not.
  const std::vector<Contact> head_on = {contact(0.0, 8.0, 180.0, 1.0)};
  const GuardResult turn = guard_motion(p, 0.0, own(0.0, 1.2), 0.0, 1.2, head_on);
  EXPECT_TRUE(turn.turned);
  EXPECT_LT(turn.predicted_min_separation_m, p.clear_distance_m);
  EXPECT_GT(turn.predicted_min_separation_m, 1.0);
}

Contact unseen(double x_m, double y_m) {
  Contact c = contact(x_m, y_m);
  c.unseen = true;
  return c;
}

TEST(SafetyGuard, StopsFartherShortOfAnUnseenHullToKeepRoomToTurn) {
  // Where a silent hull may have stopped, 8 m dead ahead: a hull that turns only under way
  // must stop where it can still turn away, farther off than from a hull that will move on.
  const SafetyGuardParams p;
  const GuardResult live = guard_motion(p, 0.0, own(0.0, 1.0), 0.0, 1.0, {contact(0.0, 8.0)});
  const GuardResult dead = guard_motion(p, 0.0, own(0.0, 1.0), 0.0, 1.0, {unseen(0.0, 8.0)});
  EXPECT_TRUE(live.slowed);
  EXPECT_TRUE(dead.slowed || dead.turned);
  if (!dead.turned) {
    EXPECT_LT(dead.speed_mps, live.speed_mps);
  }
}

TEST(SafetyGuard, AnUnseenHullStaysPutWhateverItLastReported) {
  // 6 m ahead, last heard running away at our speed: live it is left alone, unseen it is not.
  const SafetyGuardParams p;
  Contact away = contact(0.0, 6.0, 0.0, 1.0);
  EXPECT_FALSE(guard_motion(p, 0.0, own(0.0, 1.0), 0.0, 1.0, {away}).slowed);
  away.unseen = true;
  const GuardResult g = guard_motion(p, 0.0, own(0.0, 1.0), 0.0, 1.0, {away});
  EXPECT_TRUE(g.slowed || g.turned);
}

/// The guard's distances of the missions' close-quarters set: 4 m, escape 3 m within 5 m.
SafetyGuardParams close_quarters() {
  SafetyGuardParams p;
  p.clear_distance_m = 4.0;
  p.escape_distance_m = 3.0;
  p.escape_range_m = 5.0;
  return p;
}

TEST(SafetyGuard, KeepsLessRoomFromAPossibleStopThanFromAHull) {
  // Close-quarters distances (4 m, escape 3 m within 5 m): a stopped hull 3 m off the course,
  // 8 m ahead, is too close to pass at speed. Where a silent hull may have stopped, the same
  // point goes nowhere, and 2 m from it (unseen_clear_distance_m) is enough.
  SafetyGuardParams p = close_quarters();
  p.unseen_clear_distance_m = 2.0;
  const GuardResult hull = guard_motion(p, 0.0, own(0.0, 1.0), 0.0, 1.0, {contact(3.0, 8.0)});
  EXPECT_TRUE(hull.slowed || hull.turned);
  const GuardResult stop = guard_motion(p, 0.0, own(0.0, 1.0), 0.0, 1.0, {unseen(3.0, 8.0)});
  EXPECT_FALSE(stop.slowed);
  EXPECT_FALSE(stop.turned);
  EXPECT_NEAR(stop.predicted_min_separation_m, 3.0, 0.05);
  // At most the full distance: an unseen distance above it changes nothing.
  p.unseen_clear_distance_m = 6.0;
  const GuardResult capped = guard_motion(p, 0.0, own(0.0, 1.0), 0.0, 1.0, {unseen(3.0, 8.0)});
  EXPECT_TRUE(capped.slowed || capped.turned);
  // Nearer than 2 m from the stop is not clear either.
  p.unseen_clear_distance_m = 2.0;
  const GuardResult close = guard_motion(p, 0.0, own(0.0, 1.0), 0.0, 1.0, {unseen(1.5, 8.0)});
  EXPECT_TRUE(close.slowed || close.turned);
}

TEST(SafetyGuard, StandsOnForAHullThatGivesWayFromAbaftTheBeam) {
  // A hull 3 m to starboard, 2 m astern, coming up at 1.3 m/s while we hold 1.0 m/s: it passes
  // 3 m off. One ahead of us in the chain is kept 4 m off; one behind (it gives way) only
  // stand_on_clear_distance_m, 2 m here, as it keeps clear itself.
  SafetyGuardParams p = close_quarters();
  p.stand_on_clear_distance_m = 2.0;
  Contact hull = contact(3.0, -2.0, 0.0, 1.3);
  EXPECT_TRUE(guard_motion(p, 0.0, own(0.0, 1.0), 0.0, 1.0, {hull}).slowed);
  hull.gives_way = true;
  const GuardResult g = guard_motion(p, 0.0, own(0.0, 1.0), 0.0, 1.0, {hull});
  EXPECT_FALSE(g.slowed);
  EXPECT_FALSE(g.turned);
  // Ahead of the beam it is kept clear of as any other: we would run into it.
  Contact ahead = contact(3.0, 8.0);
  ahead.gives_way = true;
  EXPECT_TRUE(guard_motion(p, 0.0, own(0.0, 1.0), 0.0, 1.0, {ahead}).slowed);
  // A close call is still one: 1.5 m off, even a hull that gives way is not let by.
  hull = contact(1.5, -2.0, 0.0, 1.3);
  hull.gives_way = true;
  const GuardResult close = guard_motion(p, 0.0, own(0.0, 1.0), 0.0, 1.0, {hull});
  EXPECT_TRUE(close.slowed || close.turned);
}

TEST(SafetyGuard, SaysWhetherAHullHeardOrOnlyAPossibleStopIsInTheWay) {
  const SafetyGuardParams p;
  const GuardResult clear = guard_motion(p, 0.0, own(0.0, 1.0), 0.0, 1.0, {contact(10.0, 8.0)});
  EXPECT_FALSE(clear.heard_in_way);
  const GuardResult hull = guard_motion(p, 0.0, own(0.0, 1.0), 0.0, 1.0, {contact(0.0, 8.0)});
  EXPECT_TRUE(hull.slowed);
  EXPECT_TRUE(hull.heard_in_way);
  const GuardResult stop = guard_motion(p, 0.0, own(0.0, 1.0), 0.0, 1.0, {unseen(0.0, 8.0)});
  EXPECT_TRUE(stop.slowed || stop.turned);
  EXPECT_FALSE(stop.heard_in_way);
  const GuardResult both =
      guard_motion(p, 0.0, own(0.0, 1.0), 0.0, 1.0, {unseen(0.0, 8.0), contact(0.0, 8.5)});
  EXPECT_TRUE(both.heard_in_way);
}

TEST(SafetyGuard, PivotsOnTheSpotWhenBoxedInAtAStandstill) {
  // Stopped 2 m short of a dead hull's possible stops, across the bow: no move under way gets
  // clear; a pivot does, to a course well off the line of them, then a creep that keeps the
  // escape floor.
  SafetyGuardParams p;
  const std::vector<Contact> wreck = {unseen(-0.8, 2.0), unseen(0.0, 2.0), unseen(0.8, 2.0)};
  const GuardResult g = guard_motion(p, 0.0, own(0.0, 0.0), 10.0, 1.0, wreck);
  EXPECT_TRUE(g.pivot);
  EXPECT_DOUBLE_EQ(g.speed_mps, p.creep_speed_mps);
  EXPECT_GE(std::abs(wrap_deg_180(g.course_deg)), 45.0);
  EXPECT_GE(g.predicted_min_separation_m, p.escape_distance_m);
  // Not at a standstill, or with the pivot off: no pivot.
  EXPECT_FALSE(guard_motion(p, 0.0, own(0.0, 0.5), 10.0, 1.0, wreck).pivot);
  p.pivot = false;
  const GuardResult stuck = guard_motion(p, 0.0, own(0.0, 0.0), 10.0, 1.0, wreck);
  EXPECT_FALSE(stuck.pivot);
  EXPECT_DOUBLE_EQ(stuck.speed_mps, 0.0);
}

TEST(SafetyGuard, ValidationNamesTheField) {
  SafetyGuardParams p;
  p.clear_distance_m = -1.0;
  EXPECT_THROW(p.validate(), ConfigError);
  p = {};
  p.escape_distance_m = 3.0;  // above clear_distance_m
  try {
    p.validate();
    FAIL() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("safety_guard.escape_distance_m"), std::string::npos)
        << e.what();
  }
  p = {};
  p.step_s = 20.0;
  EXPECT_THROW(p.validate(), ConfigError);
  p = {};
  p.unseen_clear_distance_m = 0.0;
  EXPECT_THROW(p.validate(), ConfigError);
  p = {};
  p.stand_on_clear_distance_m = -1.0;
  EXPECT_THROW(p.validate(), ConfigError);
}

TEST(SafetyGuard, TurnRateFromTwoReports) {
  const SafetyGuardParams p;
  const Contact before{"k", 0.0, 0.0, 350.0, 1.0, 10.0};
  // 14 deg across north in 0.5 s: 28 deg/s, clamped.
  EXPECT_NEAR(contact_turn_rate_degps(p, before, 4.0, 10.5), p.max_contact_turn_rate_degps, 1e-9);
  EXPECT_NEAR(contact_turn_rate_degps(p, before, 346.0, 10.5), -8.0, 1e-9);
  EXPECT_DOUBLE_EQ(contact_turn_rate_degps(p, Contact{}, 10.0, 10.5), 0.0);  // first report
  EXPECT_DOUBLE_EQ(contact_turn_rate_degps(p, before, 340.0, 10.0), 0.0);    // same stamp
  EXPECT_DOUBLE_EQ(contact_turn_rate_degps(p, before, 340.0, 9.0), 0.0);     // out of order
  EXPECT_DOUBLE_EQ(contact_turn_rate_degps(p, before, 340.0, 13.0), 0.0);    // too far apart
  EXPECT_DOUBLE_EQ(contact_turn_rate_degps(p, before, kNan, 10.5), 0.0);
}

TEST(SafetyGuard, PredictsATurningContactOnItsArc) {
  // A hull 9.5 m ahead and 3 m to starboard, heading west at 0.6 m/s: running straight it
  // crosses our track ahead of us and we pass it 2.3 m off at 1 m/s. Swinging south at
  // 10 deg/s it comes round onto our bow, and the guard does not let us drive on.
  SafetyGuardParams p;
  p.contact_turn_time_constant_s = 4.0;
  Contact straight{"k", 3.0, 9.5, 270.0, 0.6, 0.0};
  EXPECT_FALSE(guard_motion(p, 0.0, own(0.0, 1.0), 0.0, 1.0, {straight}).slowed);
  Contact turning = straight;
  turning.turn_rate_degps = -10.0;  // to port: west, then south
  const GuardResult g = guard_motion(p, 0.0, own(0.0, 1.0), 0.0, 1.0, {turning});
  EXPECT_TRUE(g.slowed || g.turned);
  p.contact_turn_time_constant_s = 0.0;  // the default: straight on
  EXPECT_FALSE(guard_motion(p, 0.0, own(0.0, 1.0), 0.0, 1.0, {turning}).slowed);
}

}  // namespace
}  // namespace convoy::behaviours
