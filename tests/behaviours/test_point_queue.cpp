#include "convoy/behaviours/point_queue.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include "convoy/common/angles.h"

namespace convoy::behaviours {
namespace {

using fleet::TrajectoryPoint;

TrajectoryPoint pt(std::uint64_t seq, double x, double y) {
  TrajectoryPoint p;
  p.seq = seq;
  p.x_m = x;
  p.y_m = y;
  return p;
}

QueueGeometry geometry() {
  QueueGeometry g;
  g.capture_range_m = 2.0;
  g.slip_range_m = 10.0;
  g.ideal_range_m = 7.0;
  g.max_lag_m = 20.0;
  return g;
}

/// The range along the trail, summed from scratch.
double brute_range(const PointQueue& q, double x, double y, double tx, double ty) {
  const auto& pts = q.points();
  if (pts.empty()) return std::hypot(tx - x, ty - y);
  double r = std::hypot(pts.front().x_m - x, pts.front().y_m - y);
  for (std::size_t i = 1; i < pts.size(); ++i) {
    r += std::hypot(pts[i].x_m - pts[i - 1].x_m, pts[i].y_m - pts[i - 1].y_m);
  }
  return r + std::hypot(tx - pts.back().x_m, ty - pts.back().y_m);
}

std::vector<std::uint64_t> seqs(const std::vector<TrajectoryPoint>& v) {
  std::vector<std::uint64_t> out;
  for (const auto& p : v) out.push_back(p.seq);
  return out;
}

TEST(PointQueue, PushIgnoresNonIncreasingSeq) {
  PointQueue q(geometry());
  EXPECT_TRUE(q.push(pt(5, 0.0, 1.0)));
  EXPECT_TRUE(q.push(pt(6, 0.0, 2.0)));
  EXPECT_FALSE(q.push(pt(6, 0.0, 3.0)));  // a repeat
  EXPECT_FALSE(q.push(pt(4, 0.0, 4.0)));  // older
  EXPECT_TRUE(q.push(pt(9, 0.0, 5.0)));   // gaps are fine
  ASSERT_EQ(q.size(), 3u);
  EXPECT_EQ(q.points()[0].seq, 5u);
  EXPECT_EQ(q.points()[1].seq, 6u);
  EXPECT_EQ(q.points()[2].seq, 9u);
  EXPECT_DOUBLE_EQ(q.points()[2].y_m, 5.0);
}

TEST(PointQueue, CountsThePointsQueuedAndTheSeqsSkippedBetweenThem) {
  PointQueue q(geometry());
  q.push(pt(5, 0.0, 1.0));
  q.push(pt(6, 0.0, 2.0));
  q.push(pt(6, 0.0, 2.0));  // a repeat: neither
  q.push(pt(9, 0.0, 3.0));  // 7 and 8 never came
  TrajectoryPoint renumbered = pt(40, 0.0, 4.0);
  renumbered.convoy_id = 2;  // a new order: nothing missing before its first point
  q.push(renumbered);
  q.clear();
  EXPECT_EQ(q.points_queued(), 4u);
  EXPECT_EQ(q.points_missing(), 2u);
}

TEST(PointQueue, AnotherConvoyIdStartsItsOwnOrder) {
  // A new leader (or the convoy this one merged into) numbers its points its own way: they
  // are queued even when numbered below the old leader's, and then ordered among themselves.
  PointQueue q(geometry());
  EXPECT_TRUE(q.push(pt(300, 0.0, 1.0)));
  TrajectoryPoint renumbered = pt(12, 0.0, 2.0);
  renumbered.convoy_id = 4;
  EXPECT_TRUE(q.push(renumbered));
  renumbered.seq = 11;
  EXPECT_FALSE(q.push(renumbered));
  EXPECT_EQ(q.newest_seq(), 12u);
  EXPECT_EQ(q.size(), 2u);
}

TEST(PointQueue, CapturePopsInOrderAndReturnsThem) {
  PointQueue q(geometry());
  q.push(pt(1, 0.0, 1.0));
  q.push(pt(2, 0.0, 1.5));
  q.push(pt(3, 0.0, 5.0));
  q.push(pt(4, 0.0, 6.0));
  const auto popped = q.update(0.0, 0.0, 0.0);
  EXPECT_EQ(seqs(popped), (std::vector<std::uint64_t>{1, 2}));
  ASSERT_EQ(q.size(), 2u);
  EXPECT_EQ(q.front().seq, 3u);
  // Nothing more to pop from the same pose.
  EXPECT_TRUE(q.update(0.0, 0.0, 0.0).empty());
}

TEST(PointQueue, CaptureRangeIsInclusive) {
  PointQueue q(geometry());
  q.push(pt(1, 0.0, 2.0));
  q.push(pt(2, 0.0, 8.0));
  EXPECT_EQ(seqs(q.update(0.0, 0.0, 0.0)), (std::vector<std::uint64_t>{1}));
}

TEST(PointQueue, SlipPointWithin90DegOfHeadingIsKept) {
  PointQueue q(geometry());
  q.push(pt(1, 5.0, 0.5));  // 5 m away, bearing 84.3 deg, heading 0: 84 deg off
  EXPECT_TRUE(q.update(0.0, 0.0, 0.0).empty());
  EXPECT_EQ(q.size(), 1u);
  // Same point, heading south: 95.7 deg off on the other side.
  EXPECT_EQ(seqs(q.update(0.0, 0.0, 180.0)), (std::vector<std::uint64_t>{1}));
}

TEST(PointQueue, SlipPointBeyond90DegOfHeadingIsPopped) {
  PointQueue q(geometry());
  q.push(pt(1, 5.0, -0.5));  // bearing 95.7 deg: behind the beam on heading 0
  q.push(pt(2, 10.0, 10.0));
  EXPECT_EQ(seqs(q.update(0.0, 0.0, 0.0)), (std::vector<std::uint64_t>{1}));
  EXPECT_EQ(q.front().seq, 2u);
}

TEST(PointQueue, SlipUsesHeadingAcrossNorth) {
  PointQueue q(geometry());
  q.push(pt(1, -3.0, 3.0));                       // bearing 315 deg
  EXPECT_TRUE(q.update(0.0, 0.0, 10.0).empty());  // 55 deg off across 0/360
  EXPECT_EQ(seqs(q.update(0.0, 0.0, 50.0)), (std::vector<std::uint64_t>{1}));  // 95 deg off
}

TEST(PointQueue, PointBehindBeyondSlipRangeIsKeptAlone) {
  PointQueue q(geometry());
  q.push(pt(1, 0.0, -15.0));
  q.push(pt(2, 0.0, -17.0));  // farther: the front stays the nearest
  EXPECT_TRUE(q.update(0.0, 0.0, 0.0).empty());
  EXPECT_EQ(q.size(), 2u);
}

TEST(PointQueue, PassedPointsBeforeTheNearestArePopped) {
  PointQueue q(geometry());
  q.push(pt(1, 0.0, -15.0));   // 15 m
  q.push(pt(2, -12.0, -6.0));  // 13.4 m
  q.push(pt(3, -11.0, 0.0));   // 11 m: the nearest
  q.push(pt(4, -11.0, 12.0));  // 16.3 m
  EXPECT_EQ(seqs(q.update(0.0, 0.0, 0.0)), (std::vector<std::uint64_t>{1, 2}));
  ASSERT_EQ(q.size(), 2u);
  EXPECT_EQ(q.front().seq, 3u);
}

std::vector<TrajectoryPoint> trail_with_near_point_at(std::size_t index) {
  std::vector<TrajectoryPoint> v;
  v.push_back(pt(1, 0.0, -15.0));  // behind, beyond the slip range
  for (std::size_t i = 1; i <= 45; ++i) {
    const std::uint64_t seq = i + 1;
    if (i == index) {
      v.push_back(pt(seq, 3.0, 3.0));  // 4.2 m, 45 deg off heading: not slipped
    } else {
      v.push_back(pt(seq, 0.0, -15.0 - static_cast<double>(i)));
    }
  }
  return v;
}

TEST(PointQueue, PassedSearchLooksAtTheNext40Points) {
  {
    PointQueue q(geometry());
    for (const auto& p : trail_with_near_point_at(39)) q.push(p);  // the 40th queued point
    const auto popped = q.update(0.0, 0.0, 0.0);
    EXPECT_EQ(popped.size(), 39u);
    EXPECT_EQ(q.front().seq, 40u);
  }
  {
    PointQueue q(geometry());
    for (const auto& p : trail_with_near_point_at(40)) q.push(p);  // the 41st: out of reach
    EXPECT_TRUE(q.update(0.0, 0.0, 0.0).empty());
    EXPECT_EQ(q.front().seq, 1u);
  }
}

TEST(PointQueue, RangeAlongIsStraightLineWhenEmpty) {
  PointQueue q(geometry());
  EXPECT_DOUBLE_EQ(q.range_along_m(1.0, 2.0, 4.0, 6.0), 5.0);
}

TEST(PointQueue, RangeAlongSumsTheTrail) {
  PointQueue q(geometry());
  q.push(pt(1, 3.0, 4.0));   // own -> first: 5
  q.push(pt(2, 6.0, 8.0));   // gap 5
  q.push(pt(3, 6.0, 12.0));  // gap 4
  // last -> target: 5
  EXPECT_NEAR(q.range_along_m(0.0, 0.0, 9.0, 16.0), 19.0, 1e-12);
  EXPECT_NEAR(q.range_along_m(0.0, 0.0, 9.0, 16.0), brute_range(q, 0.0, 0.0, 9.0, 16.0), 1e-12);
}

TEST(PointQueue, RangeAlongWithOnePoint) {
  PointQueue q(geometry());
  TrajectoryPoint p = pt(1, 3.0, 4.0);
  p.heading_deg = 90.0;  // seeded heading east
  q.push(p);
  // The target is past the point, off the ray behind it: own -> point -> target.
  EXPECT_NEAR(q.range_along_m(0.0, 0.0, 3.0, 0.0), 5.0 + 4.0, 1e-12);
  EXPECT_NEAR(q.range_along_m(0.0, 0.0, 6.0, 4.0), 5.0 + 3.0, 1e-12);
}

TEST(PointQueue, RangeAlongEndsAtTheTargetWhenItIsBehindTheNewestPoint) {
  // The target forwards each point as it captures it, up to the capture range ahead of it,
  // so the newest queued point lies ahead of the target, not behind it.
  PointQueue q(geometry());
  for (std::uint64_t i = 0; i <= 10; ++i) q.push(pt(i + 1, static_cast<double>(i), 0.0));
  // own 3 m behind the first point, target 1.5 m short of the newest (10, 0): arc 3 + 8.5,
  // not 3 + 10 + 1.5 (which counts the last 1.5 m twice).
  EXPECT_NEAR(q.range_along_m(-3.0, 0.0, 8.5, 0.0), 11.5, 1e-12);
  // Beside the trail: its offset is added.
  EXPECT_NEAR(q.range_along_m(-3.0, 0.0, 5.0, 1.0), 3.0 + 5.0 + 1.0, 1e-12);
  // On or past the newest point: the sum as before.
  EXPECT_NEAR(q.range_along_m(-3.0, 0.0, 10.0, 0.0), 13.0, 1e-12);
  EXPECT_NEAR(q.range_along_m(-3.0, 0.0, 11.0, 0.0), 14.0, 1e-12);
  EXPECT_NEAR(q.range_along_m(-3.0, 0.0, 11.0, 0.0), brute_range(q, -3.0, 0.0, 11.0, 0.0), 1e-12);
}

TEST(PointQueue, ATargetThatCutAheadOfItsTrailIsNotCountedFarAhead) {
  // The target dropped points and forwarded them, so the one point queued lies 42 m beyond
  // it on the trail (seeded heading east). The follower is abreast of the target, 5 m off.
  PointQueue q(geometry());
  TrajectoryPoint p = pt(1, 50.0, 0.0);
  p.heading_deg = 90.0;
  q.push(p);
  const double own_to_point = std::hypot(40.0, 5.0);
  // own -> point, then 42 m back along the ray behind it: about zero (abreast), where
  // own -> point -> target would read 82 m.
  EXPECT_NEAR(q.range_along_m(10.0, 5.0, 8.0, 0.0), own_to_point - 42.0, 1e-12);
  EXPECT_LT(q.range_along_m(10.0, 5.0, 8.0, 0.0), 0.0);
  // Nothing is dropped for lag then: the follower is not behind.
  EXPECT_TRUE(q.drop_lagging(10.0, 5.0, 8.0, 0.0).empty());
}

TEST(PointQueue, DropLaggingMeasuresToATargetBehindTheNewestPoint) {
  // A straight trail x = 10 .. 70; the target at x = 25 (the points past it came from its
  // own drops).
  auto straight = [] {
    PointQueue q(geometry());
    for (std::uint64_t i = 0; i <= 60; ++i) {
      TrajectoryPoint p = pt(i + 1, 10.0 + static_cast<double>(i), 0.0);
      p.heading_deg = 90.0;
      q.push(p);
    }
    return q;
  };
  // 25 m behind the target: within r_d + max lag (27), so nothing is dropped, where
  // own -> trail end -> target would read 10 + 60 + 45 = 115.
  PointQueue behind = straight();
  EXPECT_NEAR(behind.range_along_m(0.0, 0.0, 25.0, 0.0), 25.0, 1e-9);
  EXPECT_TRUE(behind.drop_lagging(0.0, 0.0, 25.0, 0.0).empty());
  // 20 m off the trail: hypot(10, 20) + 15 = 37.4 > 27, so the oldest points go until
  // cutting across to the front meets the limit: front x = 19 gives 20.02 + 6 = 26.02 and
  // x = 18 gave 20.1 + 7 = 27.1.
  PointQueue off = straight();
  const auto dropped = off.drop_lagging(20.0, -20.0, 25.0, 0.0);
  EXPECT_EQ(dropped.size(), 9u);
  ASSERT_GT(off.size(), 1u);
  EXPECT_DOUBLE_EQ(off.front().x_m, 19.0);
  EXPECT_NEAR(off.range_along_m(20.0, -20.0, 25.0, 0.0), std::hypot(1.0, 20.0) + 6.0, 1e-9);
}

PointQueue hairpin_queue() {
  PointQueue q(geometry());
  const double xs[] = {5, 10, 15, 20, 20, 15, 10, 5, 0};
  const double ys[] = {0, 0, 0, 0, 5, 5, 5, 5, 5};
  for (std::uint64_t i = 0; i < 9; ++i) q.push(pt(i + 1, xs[i], ys[i]));
  return q;
}

TEST(PointQueue, DropLaggingNothingAtTheLimit) {
  QueueGeometry g = geometry();
  g.max_lag_m = 41.0;  // limit 48: the hairpin's range is 48, which does not exceed it
  PointQueue q(g);
  const PointQueue hairpin = hairpin_queue();
  for (const auto& p : hairpin.points()) q.push(p);
  EXPECT_DOUBLE_EQ(q.range_along_m(0.0, 0.0, 0.0, 8.0), 48.0);
  EXPECT_TRUE(q.drop_lagging(0.0, 0.0, 0.0, 8.0).empty());
  EXPECT_EQ(q.size(), 9u);
}

TEST(PointQueue, DropLaggingDropsOldestFirstUntilWithinLimit) {
  PointQueue q = hairpin_queue();
  // own (0,0) -> (5,0): 5, trail 40, (0,5) -> target (0,8): 3 = 48 > r_d + lag = 27.
  EXPECT_NEAR(q.range_along_m(0.0, 0.0, 0.0, 8.0), 48.0, 1e-12);
  const auto dropped = q.drop_lagging(0.0, 0.0, 0.0, 8.0);
  // Dropping (5,0)..(20,0) leaves 48, 48, 48, 43.6; (20,5): 33.8; (15,5): 24.2 <= 27.
  EXPECT_EQ(seqs(dropped), (std::vector<std::uint64_t>{1, 2, 3, 4, 5, 6}));
  ASSERT_EQ(q.size(), 3u);
  EXPECT_EQ(q.front().seq, 7u);
  const double expected = std::hypot(10.0, 5.0) + 10.0 + 3.0;
  EXPECT_NEAR(q.range_along_m(0.0, 0.0, 0.0, 8.0), expected, 1e-12);
  EXPECT_NEAR(q.range_along_m(0.0, 0.0, 0.0, 8.0), brute_range(q, 0.0, 0.0, 0.0, 8.0), 1e-12);
  EXPECT_LE(q.range_along_m(0.0, 0.0, 0.0, 8.0), 27.0);
}

TEST(PointQueue, DropLaggingKeepsAtLeastOnePoint) {
  PointQueue q = hairpin_queue();
  const auto dropped = q.drop_lagging(0.0, 0.0, 0.0, 1000.0);
  EXPECT_EQ(dropped.size(), 8u);
  ASSERT_EQ(q.size(), 1u);
  EXPECT_EQ(q.front().seq, 9u);
  EXPECT_NEAR(q.range_along_m(0.0, 0.0, 0.0, 1000.0), 5.0 + 995.0, 1e-9);
  EXPECT_TRUE(q.drop_lagging(0.0, 0.0, 0.0, 1000.0).empty());
}

TEST(PointQueue, RangeAlongStaysConsistentAfterPopsAndDrops) {
  PointQueue q(geometry());
  // A leader driving a circle of radius 20 m, seeding a point per metre; the follower drives
  // toward its queue's front at 0.8 m per step and sometimes falls far behind.
  const double r = 20.0;
  double fx = 0.0;
  double fy = -12.0;
  double fh = 90.0;
  std::uint64_t seq = 0;
  for (int step = 0; step < 600; ++step) {
    const double a = static_cast<double>(step) / r;  // 1 m of arc per step
    const double lx = r * std::sin(a);
    const double ly = r * std::cos(a) - r;
    q.push(pt(++seq, lx, ly));
    if (step % 7 == 0) q.push(pt(seq, lx + 100.0, ly));  // a repeat: ignored
    if (step > 150 && step < 250) continue;              // the follower stalls
    q.update(fx, fy, fh);
    EXPECT_NEAR(q.range_along_m(fx, fy, lx, ly), brute_range(q, fx, fy, lx, ly), 1e-9) << step;
    const auto dropped = q.drop_lagging(fx, fy, lx, ly);
    EXPECT_NEAR(q.range_along_m(fx, fy, lx, ly), brute_range(q, fx, fy, lx, ly), 1e-9) << step;
    if (!dropped.empty()) {
      EXPECT_LE(q.range_along_m(fx, fy, lx, ly), 27.0 + 1e-9);
      for (std::size_t i = 1; i < dropped.size(); ++i) {
        EXPECT_LT(dropped[i - 1].seq, dropped[i].seq);
      }
      EXPECT_LT(dropped.back().seq, q.front().seq);
    }
    if (!q.empty()) {
      const double dx = q.front().x_m - fx;
      const double dy = q.front().y_m - fy;
      const double d = std::hypot(dx, dy);
      if (d > 1e-9) {
        fh = bearing_deg(dx, dy);
        const double s = std::min(0.8, d);
        fx += s * dx / d;
        fy += s * dy / d;
      }
    }
  }
  EXPECT_GT(q.size(), 0u);
}

TEST(PointQueue, ClearEmptiesTheQueue) {
  PointQueue q = hairpin_queue();
  q.clear();
  EXPECT_TRUE(q.empty());
  EXPECT_DOUBLE_EQ(q.range_along_m(0.0, 0.0, 3.0, 4.0), 5.0);
  q.push(pt(100, 3.0, 4.0));
  q.push(pt(101, 6.0, 8.0));
  EXPECT_NEAR(q.range_along_m(0.0, 0.0, 6.0, 8.0), 10.0, 1e-12);
}

}  // namespace
}  // namespace convoy::behaviours
