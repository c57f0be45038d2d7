#include "convoy/behaviours/point_queue.h"

#include <algorithm>
#include <cmath>

#include "convoy/common/angles.h"

namespace convoy::behaviours {

namespace {

constexpr std::size_t kPassedSearchPoints = 40;

double dist(double ax, double ay, double bx, double by) {
  return std::hypot(ax - bx, ay - by);
}

double gap(const fleet::TrajectoryPoint& a, const fleet::TrajectoryPoint& b) {
  return dist(a.x_m, a.y_m, b.x_m, b.y_m);
}

}  // namespace

bool PointQueue::push(const fleet::TrajectoryPoint& point) {
  const bool same_order = newest_seq_ && point.convoy_id == newest_convoy_id_;
  if (same_order && point.seq <= *newest_seq_) return false;
  if (same_order) missing_ += point.seq - *newest_seq_ - 1;
  ++queued_;
  newest_convoy_id_ = point.convoy_id;
  if (!points_.empty()) trail_length_m_ += gap(points_.back(), point);
  points_.push_back(point);
  newest_seq_ = point.seq;
  return true;
}

void PointQueue::clear() {
  points_.clear();
  trail_length_m_ = 0.0;
}

std::vector<fleet::TrajectoryPoint> PointQueue::update(double x_m, double y_m, double heading_deg) {
  std::vector<fleet::TrajectoryPoint> popped;
  while (!points_.empty()) {
    const fleet::TrajectoryPoint& p = points_.front();
    const double d = dist(x_m, y_m, p.x_m, p.y_m);
    bool pop = d <= geometry_.capture_range_m;
    if (!pop && d <= geometry_.slip_range_m) {
      const double off = wrap_deg_180(bearing_deg(p.x_m - x_m, p.y_m - y_m) - heading_deg);
      pop = std::abs(off) > 90.0;
    }
    if (!pop) break;
    if (points_.size() > 1) trail_length_m_ -= gap(points_[0], points_[1]);
    popped.push_back(p);
    points_.pop_front();
  }
  // A point the trail has already led past: when a later point (within the next few dozen)
  // is nearer than the front, everything before the nearest is behind us. Pursuing it would
  // turn the vehicle round, so it is popped like a slipped point.
  std::size_t nearest = 0;
  double nearest_d = 1e300;
  const std::size_t horizon = std::min<std::size_t>(points_.size(), kPassedSearchPoints);
  for (std::size_t i = 0; i < horizon; ++i) {
    const double d = dist(x_m, y_m, points_[i].x_m, points_[i].y_m);
    if (d < nearest_d) {
      nearest_d = d;
      nearest = i;
    }
  }
  for (std::size_t i = 0; i < nearest; ++i) {
    trail_length_m_ -= gap(points_[0], points_[1]);
    popped.push_back(points_.front());
    points_.pop_front();
  }
  if (points_.size() <= 1) trail_length_m_ = 0.0;  // no rounding residue
  return popped;
}

PointQueue::TargetFix PointQueue::locate_target(double tx, double ty) const {
  TargetFix fix;
  if (points_.empty()) return fix;
  const double to_newest_m = dist(tx, ty, points_.back().x_m, points_.back().y_m);
  // The ray behind the first point: against the first segment, or against the first point's
  // embedded heading when it is alone.
  const fleet::TrajectoryPoint& first = points_.front();
  double bx = 0.0, by = 0.0;
  if (points_.size() > 1 && gap(points_[0], points_[1]) > 1e-9) {
    const double g = gap(points_[0], points_[1]);
    bx = (first.x_m - points_[1].x_m) / g;
    by = (first.y_m - points_[1].y_m) / g;
  } else {
    bx = -std::sin(deg_to_rad(first.heading_deg));
    by = -std::cos(deg_to_rad(first.heading_deg));
  }
  const double behind_m = std::max(0.0, (tx - first.x_m) * bx + (ty - first.y_m) * by);
  double best_arc_m = -behind_m;
  double best_offset_m = dist(tx, ty, first.x_m + behind_m * bx, first.y_m + behind_m * by);
  double arc_m = 0.0;
  for (std::size_t i = 0; i + 1 < points_.size(); ++i) {
    const fleet::TrajectoryPoint& a = points_[i];
    const fleet::TrajectoryPoint& b = points_[i + 1];
    const double len_m = gap(a, b);
    double u = 0.0;
    if (len_m > 1e-9) {
      u = std::clamp(
          ((tx - a.x_m) * (b.x_m - a.x_m) + (ty - a.y_m) * (b.y_m - a.y_m)) / (len_m * len_m), 0.0,
          1.0);
    }
    const double d = dist(tx, ty, a.x_m + u * (b.x_m - a.x_m), a.y_m + u * (b.y_m - a.y_m));
    if (d < best_offset_m) {
      best_offset_m = d;
      best_arc_m = arc_m + u * len_m;
    }
    arc_m += len_m;
  }
  fix.behind_newest = best_offset_m + 1e-6 < to_newest_m;
  fix.arc_m = best_arc_m;
  fix.offset_m = best_offset_m;
  return fix;
}

double PointQueue::range_with(const TargetFix& fix, double x_m, double y_m, double tx,
                              double ty) const {
  if (points_.empty()) return dist(x_m, y_m, tx, ty);
  const fleet::TrajectoryPoint& first = points_.front();
  const fleet::TrajectoryPoint& last = points_.back();
  const double to_first_m = dist(x_m, y_m, first.x_m, first.y_m);
  if (fix.behind_newest) return to_first_m + fix.arc_m + fix.offset_m;
  return to_first_m + trail_length_m_ + dist(last.x_m, last.y_m, tx, ty);
}

double PointQueue::range_along_m(double x_m, double y_m, double target_x_m,
                                 double target_y_m) const {
  return range_with(locate_target(target_x_m, target_y_m), x_m, y_m, target_x_m, target_y_m);
}

std::vector<fleet::TrajectoryPoint> PointQueue::drop_lagging(double x_m, double y_m,
                                                             double target_x_m, double target_y_m) {
  std::vector<fleet::TrajectoryPoint> dropped;
  const double limit = geometry_.ideal_range_m + geometry_.max_lag_m;
  // The target is located once: dropping the first point moves the arc origin forward by the
  // dropped gap and leaves the rest of the trail, and so the target's place on it, unchanged.
  TargetFix fix = locate_target(target_x_m, target_y_m);
  while (points_.size() > 1 && range_with(fix, x_m, y_m, target_x_m, target_y_m) > limit) {
    const double g = gap(points_[0], points_[1]);
    trail_length_m_ -= g;
    fix.arc_m -= g;
    dropped.push_back(points_.front());
    points_.pop_front();
  }
  if (points_.size() <= 1) trail_length_m_ = 0.0;
  return dropped;
}

}  // namespace convoy::behaviours
