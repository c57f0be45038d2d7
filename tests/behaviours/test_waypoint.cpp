#include "convoy/behaviours/waypoint.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstddef>
#include <memory>
#include <vector>

#include "convoy/common/angles.h"
#include "convoy/helm/helm.h"

namespace convoy::behaviours {
namespace {

const std::vector<helm::Contact> kNoContacts;

helm::HelmContext at(double x, double y, double heading_deg, double t = 0.0) {
  helm::HelmContext ctx;
  ctx.time_s = t;
  ctx.nav.x_m = x;
  ctx.nav.y_m = y;
  ctx.nav.heading_deg = heading_deg;
  ctx.nav.speed_mps = 1.0;
  ctx.nav.stamp_s = t;
  ctx.contacts = &kNoContacts;
  return ctx;
}

WaypointParams params(std::vector<Point2> points, int laps = 1) {
  WaypointParams p;
  p.points = std::move(points);
  p.laps = laps;
  p.speed_mps = 1.2;
  p.capture_radius_m = 3.0;
  p.slip_radius_m = 8.0;
  p.lead_distance_m = 6.0;
  return p;
}

/// Drives the helm's decision with a kinematic vehicle: 1 m per tick along the chosen course.
struct Drive {
  explicit Drive(const WaypointParams& p, double x0, double y0)
      : wp(helm.add(std::make_unique<BhvWaypoint>("waypoint", p))), x(x0), y(y0) {}

  /// Runs until the helm stops or max_ticks; records the leg index and position per tick.
  void run(int max_ticks) {
    for (int i = 0; i < max_ticks; ++i) {
      const helm::HelmDecision d = helm.tick(at(x, y, heading, i));
      legs.push_back(wp->leg_index());
      if (d.all_stop) {
        last = d;
        return;
      }
      courses.push_back(d.course_deg);
      EXPECT_NEAR(d.speed_mps, 1.2, 1e-12);
      heading = d.course_deg;
      x += std::sin(deg_to_rad(heading));
      y += std::cos(deg_to_rad(heading));
      xs.push_back(x);
      ys.push_back(y);
    }
  }

  helm::Helm helm;
  BhvWaypoint* wp;
  double x;
  double y;
  double heading = 0.0;
  std::vector<std::size_t> legs;  ///< leg index after each tick
  std::vector<double> xs;         ///< position after each move
  std::vector<double> ys;
  std::vector<double> courses;
  helm::HelmDecision last;
};

TEST(BhvWaypoint, StraightRouteReachesBothPointsAndCompletes) {
  Drive drive(params({{0.0, 20.0}, {0.0, 40.0}}), 0.0, 0.0);
  EXPECT_EQ(drive.wp->route_size(), 2u);
  drive.run(200);
  EXPECT_EQ(drive.wp->state(), helm::BehaviourState::kComplete);
  EXPECT_TRUE(drive.wp->finished());
  EXPECT_EQ(drive.wp->leg_index(), 2u);
  EXPECT_TRUE(drive.last.all_stop);
  EXPECT_EQ(drive.last.all_stop_reason, "no objective");
  // Straight north all the way; each point captured 3 m short of it.
  for (const double c : drive.courses) EXPECT_DOUBLE_EQ(c, 0.0);
  EXPECT_NEAR(drive.x, 0.0, 1e-9);
  EXPECT_NEAR(drive.y, 37.0, 1e-9);
  std::size_t first_advance = 0;
  while (drive.legs[first_advance] == 0) ++first_advance;
  EXPECT_EQ(drive.legs[first_advance], 1u);
  EXPECT_NEAR(drive.ys[first_advance - 1], 17.0, 1e-9);  // the position it was ticked at
}

TEST(BhvWaypoint, TwoLapsOfASquareVisitEightWaypointsInOrder) {
  const std::vector<Point2> square = {{0.0, 20.0}, {20.0, 20.0}, {20.0, 0.0}, {0.0, 0.0}};
  const WaypointParams p = params(square, 2);
  Drive drive(p, 0.0, -5.0);
  ASSERT_EQ(drive.wp->route_size(), 8u);
  drive.run(1000);
  EXPECT_EQ(drive.wp->state(), helm::BehaviourState::kComplete);
  EXPECT_EQ(drive.wp->leg_index(), 8u);
  // The leg index only ever steps by one, through 0..8, and each step happens within the slip
  // radius of the waypoint it leaves behind.
  std::vector<std::size_t> seen = {drive.legs.front()};
  double px = 0.0;
  double py = -5.0;
  for (std::size_t i = 0; i < drive.legs.size(); ++i) {
    const std::size_t before = i == 0 ? 0 : drive.legs[i - 1];
    const std::size_t now = drive.legs[i];
    ASSERT_GE(now, before);
    ASSERT_LE(now - before, 1u) << "tick " << i;
    if (now != before) {
      seen.push_back(now);
      const Point2& w = square[before % square.size()];
      EXPECT_LE(std::hypot(w.x_m - px, w.y_m - py), p.slip_radius_m) << "leg " << before;
    }
    if (i < drive.xs.size()) {
      px = drive.xs[i];
      py = drive.ys[i];
    }
  }
  EXPECT_EQ(seen, (std::vector<std::size_t>{0, 1, 2, 3, 4, 5, 6, 7, 8}));
}

/// Course utility of the waypoint's grid row at its speed, as the behaviour wrote it.
double course_utility(const helm::UtilityGrid& g, int c) {
  return 2.0 * g.at(c, 12) - 100.0;  // 0.5 * course + 0.5 * speed (100 at 1.2 m/s)
}

TEST(BhvWaypoint, CourseAimsAtTheLeadPointOnTheTrackLine) {
  BhvWaypoint wp("waypoint", params({{0.0, 0.0}, {0.0, 100.0}}));
  helm::UtilityGrid grid;
  // The lead-in leg runs north from (0, -20), where the behaviour starts.
  helm::BehaviourOutput out = wp.tick(at(0.0, -20.0, 0.0), grid);
  EXPECT_TRUE(out.has_objective);
  EXPECT_DOUBLE_EQ(out.priority_weight, 100.0);
  // 3 m east of the line: the lead point is 6 m ahead on the line, at (0, -9).
  out = wp.tick(at(3.0, -15.0, 0.0), grid);
  ASSERT_TRUE(out.has_objective);
  EXPECT_EQ(wp.leg_index(), 0u);
  const double expected = 360.0 - rad_to_deg(std::atan2(3.0, 6.0));  // 333.43 deg
  for (int c = 0; c < helm::kCourseCount; c += 7) {
    const double d = std::abs(wrap_deg_180(c - expected));
    EXPECT_NEAR(course_utility(grid, c), 100.0 * (1.0 - d / 180.0), 2e-3) << c;
  }
  // Both neighbours of the true course: the peak lies between them at 333.43.
  const double u333 = course_utility(grid, 333);
  const double u334 = course_utility(grid, 334);
  EXPECT_NEAR((667.0 - 1.8 * (u333 - u334)) / 2.0, expected, 1e-2);

  // Mirrored: 3 m west of the line.
  out = wp.tick(at(-3.0, -15.0, 0.0), grid);
  const double mirrored = rad_to_deg(std::atan2(3.0, 6.0));  // 26.57 deg
  EXPECT_NEAR(course_utility(grid, 26), 100.0 * (1.0 - (mirrored - 26.0) / 180.0), 2e-3);
  EXPECT_NEAR(course_utility(grid, 27), 100.0 * (1.0 - (27.0 - mirrored) / 180.0), 2e-3);
}

TEST(BhvWaypoint, HelmTurnsTowardTheLine) {
  helm::Helm h;
  h.add(std::make_unique<BhvWaypoint>("waypoint", params({{0.0, 0.0}, {0.0, 100.0}})));
  h.tick(at(0.0, -20.0, 0.0));
  EXPECT_DOUBLE_EQ(h.tick(at(3.0, -15.0, 0.0)).course_deg, 333.0);
  EXPECT_DOUBLE_EQ(h.tick(at(-3.0, -15.0, 0.0)).course_deg, 27.0);
}

TEST(BhvWaypoint, LeadPointBeyondTheLegEndAimsAtTheWaypoint) {
  BhvWaypoint wp("waypoint", params({{0.0, 0.0}, {0.0, 100.0}}));
  helm::UtilityGrid grid;
  wp.tick(at(0.0, -20.0, 0.0), grid);
  wp.tick(at(3.0, -15.0, 0.0), grid);
  // 4 m short of the waypoint, 3 m off the line: 16 + 6 > 20, so steer at (0, 0) itself.
  wp.tick(at(3.0, -4.0, 0.0), grid);
  EXPECT_EQ(wp.leg_index(), 0u);
  const double expected = 360.0 - rad_to_deg(std::atan2(3.0, 4.0));  // 323.13 deg
  EXPECT_NEAR(course_utility(grid, 323), 100.0 * (1.0 - (expected - 323.0) / 180.0), 2e-3);
  EXPECT_NEAR(course_utility(grid, 324), 100.0 * (1.0 - (324.0 - expected) / 180.0), 2e-3);
}

TEST(BhvWaypoint, PassedWaypointInsideSlipRadiusAdvances) {
  BhvWaypoint wp("waypoint", params({{0.0, 0.0}, {0.0, 100.0}}));
  helm::UtilityGrid grid;
  wp.tick(at(0.0, -20.0, 0.0), grid);
  wp.tick(at(5.0, -1.0, 0.0), grid);  // 5.1 m: outside capture, not past the perpendicular
  EXPECT_EQ(wp.leg_index(), 0u);
  wp.tick(at(5.0, 1.0, 0.0), grid);  // past the perpendicular through (0, 0), inside slip
  EXPECT_EQ(wp.leg_index(), 1u);
}

TEST(BhvWaypoint, GrowingRangeInsideSlipRadiusAdvances) {
  BhvWaypoint wp("waypoint", params({{0.0, 0.0}, {0.0, 100.0}}));
  helm::UtilityGrid grid;
  wp.tick(at(0.0, -20.0, 0.0), grid);
  wp.tick(at(5.0, -2.0, 90.0), grid);  // 5.39 m
  EXPECT_EQ(wp.leg_index(), 0u);
  wp.tick(at(5.5, -2.0, 90.0), grid);  // 5.85 m: growing
  EXPECT_EQ(wp.leg_index(), 1u);
}

TEST(BhvWaypoint, AssignRestartsACompletedRoute) {
  BhvWaypoint wp("waypoint", params({{0.0, 2.0}}));
  helm::UtilityGrid grid;
  EXPECT_FALSE(wp.tick(at(0.0, 0.0, 0.0), grid).has_objective);
  EXPECT_EQ(wp.state(), helm::BehaviourState::kComplete);
  wp.assign({{0.0, 50.0}, {10.0, 50.0}}, 1, 1.0);
  EXPECT_EQ(wp.state(), helm::BehaviourState::kIdle);
  EXPECT_EQ(wp.leg_index(), 0u);
  EXPECT_EQ(wp.route_size(), 2u);
  EXPECT_TRUE(wp.tick(at(0.0, 0.0, 0.0), grid).has_objective);
}

// A 100 m square, two laps unrolled: legs 1..7 join its corners.
const std::vector<Point2> kSquareTwice = {{0, 0}, {100, 0}, {100, 100}, {0, 100},
                                          {0, 0}, {100, 0}, {100, 100}, {0, 100}};

TEST(ResumeLeg, PicksTheNearestLegInTheLapTheProgressSays) {
  // Halfway up the east side: leg 2 in the first lap (150 m driven), leg 6 in the second.
  EXPECT_EQ(resume_leg(kSquareTwice, {101.0, 50.0}, 150.0), 2u);
  EXPECT_EQ(resume_leg(kSquareTwice, {101.0, 50.0}, 550.0), 6u);
  // A progress estimate 40 m off still tells the laps apart ...
  EXPECT_EQ(resume_leg(kSquareTwice, {101.0, 50.0}, 510.0), 6u);
  // ... and does not pull a vehicle onto a leg 20 m further away.
  EXPECT_EQ(resume_leg(kSquareTwice, {50.0, 99.0}, 200.0), 3u);
}

TEST(ResumeLeg, BeforeTheFirstPointIsTheLeadIn) {
  EXPECT_EQ(resume_leg(kSquareTwice, {-20.0, -5.0}, 0.0), 0u);
  EXPECT_EQ(resume_leg({}, {0.0, 0.0}, 0.0), 0u);
}

TEST(BhvWaypoint, ResumeDrivesOnFromTheLegItIsOn) {
  // A vehicle on the second leg of the square, heading north: it carries on north to
  // (100, 100) along the track line x = 100, instead of turning back to the first point.
  Drive d(params({{0, 0}}), 100.0, 40.0);
  d.wp->resume({{0, 0}, {100, 0}, {100, 100}, {0, 100}}, 1, 1.2, {100.0, 40.0}, 140.0);
  EXPECT_EQ(d.wp->leg_index(), 2u);
  d.run(60);
  ASSERT_FALSE(d.courses.empty());
  EXPECT_NEAR(d.courses.front(), 0.0, 1.0);
  EXPECT_EQ(d.legs.back(), 3u);
  for (std::size_t i = 0; i + 1 < d.ys.size() && d.ys[i] < 95.0; ++i) {
    EXPECT_NEAR(d.xs[i], 100.0, 0.5);
  }
}

}  // namespace
}  // namespace convoy::behaviours
