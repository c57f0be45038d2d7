#include "convoy/metrics/trail_projection.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <vector>

#include "convoy/common/angles.h"
#include "convoy/common/seeded_rng.h"

namespace convoy::metrics {
namespace {

// A trail driven east from the origin, one vertex per metre up to x = length_m.
LeaderTrail straight_trail(int length_m) {
  LeaderTrail trail(0.0, 0.0, 90.0, 1.0);
  for (int x = 1; x <= length_m; ++x) trail.extend(x, 0.0, 1.0);
  return trail;
}

TEST(LeaderTrail, ProjectsWithArcAndCrossTrack) {
  const LeaderTrail trail = straight_trail(10);
  EXPECT_DOUBLE_EQ(trail.end_arc_m(), 10.0);
  const TrailProjection p = trail.project_global(3.25, -2.0);
  EXPECT_EQ(p.segment, 3);
  EXPECT_DOUBLE_EQ(p.fraction, 0.25);
  EXPECT_DOUBLE_EQ(p.arc_m, 3.25);
  EXPECT_DOUBLE_EQ(p.cross_track_m, 2.0);
}

TEST(LeaderTrail, AheadOfTheLeaderProjectsOntoItsNewestPosition) {
  const LeaderTrail trail = straight_trail(10);
  const TrailProjection p = trail.project_global(14.0, 3.0);
  EXPECT_DOUBLE_EQ(p.arc_m, 10.0);
  EXPECT_DOUBLE_EQ(p.cross_track_m, 5.0);
}

TEST(LeaderTrail, RayBehindTheStartGivesNegativeArc) {
  // Heading 45 deg: the ray runs south-west from (10, 20).
  LeaderTrail trail(10.0, 20.0, 45.0, 1.5);
  const double d = 6.0 / std::sqrt(2.0);
  const TrailProjection p = trail.project_global(10.0 - d - 1.0, 20.0 - d + 1.0);
  EXPECT_EQ(p.segment, -1);
  EXPECT_NEAR(p.arc_m, -6.0, 1e-12);
  EXPECT_NEAR(p.cross_track_m, std::sqrt(2.0), 1e-12);
  EXPECT_DOUBLE_EQ(trail.speed_at(p), 1.5);
}

TEST(LeaderTrail, LeaderAtRestDoesNotGrowTheTrail) {
  LeaderTrail trail(0.0, 0.0, 0.0, 0.0);
  for (int i = 0; i < 1000; ++i) trail.extend(0.0, 0.001 * (i % 3), 0.0);
  EXPECT_LE(trail.vertex_count(), 2);
  EXPECT_NEAR(trail.end_arc_m(), 0.0, 0.01);
  trail.extend(0.0, 0.005, 0.2);  // still within the spacing: the tail moves
  EXPECT_EQ(trail.vertex_count(), 2);
  EXPECT_DOUBLE_EQ(trail.end_arc_m(), 0.005);
  trail.extend(0.0, 2.0, 1.0);  // committed
  EXPECT_EQ(trail.vertex_count(), 2);
  EXPECT_DOUBLE_EQ(trail.end_arc_m(), 2.0);
}

TEST(LeaderTrail, PreviousProjectionOnTheTailStaysValid) {
  LeaderTrail trail = straight_trail(5);
  trail.extend(5.004, 0.0, 1.0);  // tail
  const TrailProjection on_tail = trail.project_global(5.004, 1.0);
  EXPECT_EQ(on_tail.segment, 5);
  trail.extend(6.0, 0.0, 1.0);  // the tail becomes a committed vertex
  const TrailProjection p = trail.project_near(5.5, 1.0, on_tail, 1.0, 1.0);
  EXPECT_EQ(p.segment, 5);
  EXPECT_DOUBLE_EQ(p.arc_m, 5.5);
}

TEST(LeaderTrail, SpeedIsInterpolatedAlongTheSegment) {
  LeaderTrail trail(0.0, 0.0, 0.0, 1.0);
  trail.extend(0.0, 4.0, 2.0);
  trail.extend(0.0, 8.0, 0.0);
  EXPECT_DOUBLE_EQ(trail.speed_at(trail.project_global(1.0, 1.0)), 1.25);
  EXPECT_DOUBLE_EQ(trail.speed_at(trail.project_global(-1.0, 7.0)), 0.5);
}

TEST(LeaderTrail, WindowIgnoresACloserLegOutsideIt) {
  // A hairpin: east along y = 0 to x = 100, north 2 m, back west along y = 2.
  LeaderTrail trail = straight_trail(100);
  trail.extend(100.0, 2.0, 1.0);
  for (int x = 99; x >= 0; --x) trail.extend(x, 2.0, 1.0);
  const TrailProjection previous = trail.project_global(50.0, -0.5);
  EXPECT_DOUBLE_EQ(previous.arc_m, 50.0);

  const TrailProjection near = trail.project_near(50.0, 1.2, previous, 20.0, 20.0);
  EXPECT_DOUBLE_EQ(near.arc_m, 50.0);
  EXPECT_NEAR(near.cross_track_m, 1.2, 1e-12);
  const TrailProjection global = trail.project_global(50.0, 1.2);
  EXPECT_DOUBLE_EQ(global.arc_m, 152.0);
  EXPECT_NEAR(global.cross_track_m, 0.8, 1e-12);
}

TEST(LeaderTrail, HeadingKeepsTheLegDrivenTheSameWay) {
  // A hairpin east along y = 0 to x = 20, north 2 m, back west along y = 2. A vehicle at
  // (15, 0.8) heading west is nearer the eastbound leg; with its heading it projects onto the
  // westbound one it drives along (arc 20 + 2 + 5), as long as the window holds that leg.
  LeaderTrail trail = straight_trail(20);
  trail.extend(20.0, 2.0, 1.0);
  for (int x = 19; x >= 0; --x) trail.extend(x, 2.0, 1.0);
  TrailProjection previous = trail.project_global(20.5, 1.0);
  EXPECT_DOUBLE_EQ(previous.arc_m, 21.0);
  const TrailProjection plain = trail.project_near(15.0, 0.8, previous, 20.0, 20.0);
  EXPECT_DOUBLE_EQ(plain.arc_m, 15.0);
  const TrailProjection west = trail.project_near(15.0, 0.8, previous, 20.0, 20.0, 270.0);
  EXPECT_DOUBLE_EQ(west.arc_m, 27.0);
  EXPECT_NEAR(west.cross_track_m, 1.2, 1e-12);
  // Heading east it keeps the eastbound leg.
  EXPECT_DOUBLE_EQ(trail.project_near(15.0, 0.8, previous, 20.0, 20.0, 90.0).arc_m, 15.0);
  // No leg of the window within 90 deg of the heading: the plain nearest point.
  const TrailProjection early = trail.project_global(10.0, -0.5);
  EXPECT_DOUBLE_EQ(trail.project_near(15.0, 0.8, early, 5.0, 5.0, 270.0).arc_m, 15.0);
}

TEST(LeaderTrail, OverlappingLapsKeepTheCurrentLap) {
  // A 10 m square run twice: every point of lap 2 lies on lap 1 as well.
  LeaderTrail trail(0.0, 0.0, 90.0, 1.0);
  const double corners[4][2] = {{10.0, 0.0}, {10.0, 10.0}, {0.0, 10.0}, {0.0, 0.0}};
  for (int lap = 0; lap < 2; ++lap) {
    for (const auto& c : corners) trail.extend(c[0], c[1], 1.0);
  }
  EXPECT_DOUBLE_EQ(trail.end_arc_m(), 80.0);
  const TrailProjection lap1 = trail.project_global(5.0, 0.0);
  EXPECT_DOUBLE_EQ(lap1.arc_m, 5.0);  // ties go to the lowest arc

  TrailProjection previous = lap1;
  previous.segment = 4;
  previous.fraction = 0.4;
  previous.arc_m = 44.0;  // lap 2, 4 m along the first side
  const TrailProjection lap2 = trail.project_near(5.0, 0.0, previous, 3.0, 3.0);
  EXPECT_EQ(lap2.segment, 4);
  EXPECT_DOUBLE_EQ(lap2.arc_m, 45.0);
}

TEST(LeaderTrail, WithinPicksTheCloseStretchNearestTheArcAsked) {
  // East along y = 0 to x = 20, north to y = 4, back west along y = 4: two legs 4 m apart.
  LeaderTrail trail(0.0, 0.0, 90.0, 1.0);
  for (int x = 1; x <= 20; ++x) trail.extend(x, 0.0, 1.0);
  for (int y = 1; y <= 4; ++y) trail.extend(20.0, y, 1.0);
  for (int x = 19; x >= 0; --x) trail.extend(x, 4.0, 1.0);
  // (5, 2) is 2 m from both legs: arc 5 on the first, 24 + 15 = 39 on the second.
  const auto first = trail.project_within(5.0, 2.0, 3.0, 0.0, std::nullopt);
  ASSERT_TRUE(first.has_value());
  EXPECT_DOUBLE_EQ(first->arc_m, 5.0);
  const auto second = trail.project_within(5.0, 2.0, 3.0, 40.0, std::nullopt);
  ASSERT_TRUE(second.has_value());
  EXPECT_DOUBLE_EQ(second->arc_m, 39.0);
  // Heading west: the second leg even when the arc asked is nearer the first.
  const auto west = trail.project_within(5.0, 2.0, 3.0, 0.0, 270.0);
  ASSERT_TRUE(west.has_value());
  EXPECT_DOUBLE_EQ(west->arc_m, 39.0);
  // Nothing within 1 m.
  EXPECT_FALSE(trail.project_within(5.0, 2.0, 1.0, 0.0, std::nullopt).has_value());
}

TEST(LeaderTrail, NearSearchMatchesABruteForceScanOfTheWindow) {
  // A seeded random walk that turns hard and crosses itself; every step is committed.
  SeededRng rng(7);
  std::vector<std::array<double, 3>> v = {{0.0, 0.0, 0.0}};  // x, y, arc
  LeaderTrail trail(0.0, 0.0, 30.0, 1.0);
  double heading = 0.5;
  for (int i = 0; i < 3000; ++i) {
    heading += 0.6 * rng.normal();
    const double step = 0.02 + 0.5 * rng.uniform();
    const std::array<double, 3> last = v.back();
    v.push_back({last[0] + step * std::sin(heading), last[1] + step * std::cos(heading), 0.0});
    v.back()[2] = last[2] + std::hypot(v.back()[0] - last[0], v.back()[1] - last[1]);
    trail.extend(v.back()[0], v.back()[1], 1.0);
  }
  ASSERT_EQ(trail.vertex_count(), static_cast<int>(v.size()));

  const auto distance_to_segment = [&](double x, double y, std::size_t j) {
    const double sx = v[j + 1][0] - v[j][0];
    const double sy = v[j + 1][1] - v[j][1];
    const double f =
        std::clamp(((x - v[j][0]) * sx + (y - v[j][1]) * sy) / (sx * sx + sy * sy), 0.0, 1.0);
    return std::hypot(x - v[j][0] - f * sx, y - v[j][1] - f * sy);
  };
  for (int q = 0; q < 2000; ++q) {
    const auto j0 = static_cast<std::size_t>(rng.uniform() * static_cast<double>(v.size() - 1));
    const double f0 = rng.uniform();
    const TrailProjection previous{static_cast<int>(j0), f0,
                                   v[j0][2] + f0 * (v[j0 + 1][2] - v[j0][2]), 0.0};
    const double x = v[j0][0] + 10.0 * rng.normal();
    const double y = v[j0][1] + 10.0 * rng.normal();
    const double behind = 30.0 * rng.uniform();
    const double ahead = 30.0 * rng.uniform();

    double expected = std::numeric_limits<double>::infinity();
    for (std::size_t j = 0; j + 1 < v.size(); ++j) {
      if (v[j + 1][2] >= previous.arc_m - behind && v[j][2] <= previous.arc_m + ahead) {
        expected = std::min(expected, distance_to_segment(x, y, j));
      }
    }
    if (previous.arc_m - behind <= 0.0) {
      // The ray runs back from the origin, opposite the first heading of 30 deg.
      const double bx = -std::sin(deg_to_rad(30.0));
      const double by = -std::cos(deg_to_rad(30.0));
      const double t = std::max(0.0, x * bx + y * by);
      expected = std::min(expected, std::hypot(x - t * bx, y - t * by));
    }
    const TrailProjection p = trail.project_near(x, y, previous, behind, ahead);
    ASSERT_NEAR(p.cross_track_m, expected, 1e-9) << "query " << q;
    if (p.segment >= 0) {
      // Steps are at most 0.52 m, so a segment meeting the window ends within that of it.
      ASSERT_GE(p.arc_m, previous.arc_m - behind - 0.52) << "query " << q;
      ASSERT_LE(p.arc_m, previous.arc_m + ahead + 0.52) << "query " << q;
    }
  }
}

}  // namespace
}  // namespace convoy::metrics
