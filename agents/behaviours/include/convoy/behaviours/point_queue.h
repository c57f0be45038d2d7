#pragma once
// A follower's convoy point queue (paper section III.C, convoy-facts section 1).
//
// Points arrive from the target in seeding order and are pursued oldest first. update() pops
// the front point while it is within the capture range, or within the slip range and more
// than 90 deg off the current heading, and pops every point before the nearest of the next 40
// (points the vehicle has already passed); popped points are returned so that the caller can
// forward them to its own follower. The range to the target is measured along the queued
// trail: |own -> first| + sum |p_i -> p_i+1| + |last -> target| (straight line when empty).
// That holds when the target is at or past the newest point. Usually it is not: the target
// forwards a point when it captures it, up to the capture range ahead of itself, and a target
// that dropped points and cut ahead (or swerved) forwarded trail it has not driven. The sum
// would then count the trail beyond the target twice (about 3 m in steady convoying, so
// followers closed up to r_d - 3), and read a follower abreast of a cutting target as tens of
// metres behind. So when some point of the trail is nearer the target than the newest point,
// the target is placed at its nearest point on the trail, at arc a from the first point and
// offset d from it, and the range is |own -> first| + a + d. The trail there is the queued
// polyline plus a ray behind the first point (against the first segment, or against the
// point's embedded heading when it is alone), so a < 0 for a target behind the first point,
// and the range is negative for one behind this vehicle.
// When that range exceeds r_d + max lag, the oldest points are dropped: this vehicle cuts
// ahead along its trail, but the dropped points are still part of the leader's trail and are
// returned for forwarding, so the followers behind keep the whole trail.

#include <cstddef>
#include <deque>
#include <optional>
#include <vector>

#include "convoy/behaviours/params.h"
#include "convoy/fleet/messages.h"

namespace convoy::behaviours {

struct QueueGeometry {
  double capture_range_m = 2.0;
  double slip_range_m = 10.0;
  double ideal_range_m = 7.0;
  double max_lag_m = 20.0;
};

class PointQueue {
 public:
  explicit PointQueue(const QueueGeometry& geometry) : geometry_(geometry) {}

  /// Appends a point; points not newer (by seq) than the newest seen of the same convoy id
  /// are ignored. A point of another convoy id (a new leader's, or a convoy this one merged
  /// into) starts its seeding order afresh. Returns whether it was queued.
  bool push(const fleet::TrajectoryPoint& point);
  /// Points queued so far, and points missing between them: the seqs skipped from one
  /// queued point to the next of the same convoy id (lost on the way, never repaired, or
  /// never sent to this vehicle). Both kept across clear().
  std::uint64_t points_queued() const { return queued_; }
  std::uint64_t points_missing() const { return missing_; }
  /// The seq of the newest point queued so far, if any (kept across clear()).
  std::optional<std::uint64_t> newest_seq() const { return newest_seq_; }

  /// Pops captured/slipped points for the vehicle at (x, y) on heading_deg.
  std::vector<fleet::TrajectoryPoint> update(double x_m, double y_m, double heading_deg);

  /// Range along the trail from (x, y) to the target at (tx, ty).
  double range_along_m(double x_m, double y_m, double target_x_m, double target_y_m) const;

  /// Drops the oldest points while the range along exceeds r_d + max lag (keeps at least
  /// one). Returns the dropped points, oldest first.
  std::vector<fleet::TrajectoryPoint> drop_lagging(double x_m, double y_m, double target_x_m,
                                                   double target_y_m);

  bool empty() const { return points_.empty(); }
  std::size_t size() const { return points_.size(); }
  const fleet::TrajectoryPoint& front() const { return points_.front(); }
  const std::deque<fleet::TrajectoryPoint>& points() const { return points_; }
  void clear();

 private:
  /// Where the target sits along the queued trail: arc from the first point and offset.
  struct TargetFix {
    bool behind_newest = false;  ///< the target is nearer the trail than the newest point
    double arc_m = 0.0;
    double offset_m = 0.0;
  };
  TargetFix locate_target(double target_x_m, double target_y_m) const;
  double range_with(const TargetFix& fix, double x_m, double y_m, double target_x_m,
                    double target_y_m) const;

  QueueGeometry geometry_;
  std::deque<fleet::TrajectoryPoint> points_;
  double trail_length_m_ = 0.0;  ///< sum of |p_i -> p_i+1| over the queue, kept incrementally
  std::optional<std::uint64_t> newest_seq_;
  std::uint32_t newest_convoy_id_ = 0;
  std::uint64_t queued_ = 0;
  std::uint64_t missing_ = 0;
};

}  // namespace convoy::behaviours
