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
  if (newest_seq_ && point.seq <= *newest_seq_) return false;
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

double PointQueue::range_along_m(double x_m, double y_m, double target_x_m,
                                 double target_y_m) const {
  if (points_.empty()) return dist(x_m, y_m, target_x_m, target_y_m);
  const fleet::TrajectoryPoint& first = points_.front();
  const fleet::TrajectoryPoint& last = points_.back();
  return dist(x_m, y_m, first.x_m, first.y_m) + trail_length_m_ +
         dist(last.x_m, last.y_m, target_x_m, target_y_m);
}

std::vector<fleet::TrajectoryPoint> PointQueue::drop_lagging(double x_m, double y_m,
                                                             double target_x_m, double target_y_m) {
  std::vector<fleet::TrajectoryPoint> dropped;
  const double limit = geometry_.ideal_range_m + geometry_.max_lag_m;
  while (points_.size() > 1 && range_along_m(x_m, y_m, target_x_m, target_y_m) > limit) {
    trail_length_m_ -= gap(points_[0], points_[1]);
    dropped.push_back(points_.front());
    points_.pop_front();
  }
  if (points_.size() <= 1) trail_length_m_ = 0.0;
  return dropped;
}

}  // namespace convoy::behaviours
