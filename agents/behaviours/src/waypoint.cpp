#include "convoy/behaviours/waypoint.h"

#include <algorithm>
#include <cmath>

#include "convoy/common/angles.h"

namespace convoy::behaviours {

BhvWaypoint::BhvWaypoint(std::string name, const WaypointParams& params)
    : helm::Behaviour(std::move(name)), params_(params) {
  params_.validate();
  build_route();
}

void BhvWaypoint::assign(const std::vector<Point2>& points, int laps, double speed_mps) {
  WaypointParams next = params_;
  next.points = points;
  next.laps = laps;
  next.speed_mps = speed_mps;
  next.validate();
  params_ = next;
  build_route();
  on_run_start();
  if (state() == helm::BehaviourState::kComplete) set_state(helm::BehaviourState::kIdle);
}

std::size_t resume_leg(const std::vector<Point2>& route, Point2 at, double progress_m) {
  constexpr double kProgressWeight = 0.1;
  if (route.empty()) return 0;
  std::size_t best = 0;
  double best_score = std::hypot(route[0].x_m - at.x_m, route[0].y_m - at.y_m) +
                      kProgressWeight * std::abs(progress_m);
  double start_m = 0.0;  // route distance at the leg's first point
  for (std::size_t i = 1; i < route.size(); ++i) {
    const Point2& a = route[i - 1];
    const Point2& b = route[i];
    const double lx = b.x_m - a.x_m;
    const double ly = b.y_m - a.y_m;
    const double length_m = std::hypot(lx, ly);
    double along_m = 0.0;
    if (length_m > 1e-9) {
      along_m =
          std::clamp(((at.x_m - a.x_m) * lx + (at.y_m - a.y_m) * ly) / length_m, 0.0, length_m);
    }
    const double fx = length_m > 1e-9 ? a.x_m + along_m * lx / length_m : a.x_m;
    const double fy = length_m > 1e-9 ? a.y_m + along_m * ly / length_m : a.y_m;
    const double score = std::hypot(at.x_m - fx, at.y_m - fy) +
                         kProgressWeight * std::abs(progress_m - (start_m + along_m));
    if (score < best_score) {
      best_score = score;
      best = i;
    }
    start_m += length_m;
  }
  return best;
}

void BhvWaypoint::resume(const std::vector<Point2>& points, int laps, double speed_mps, Point2 at,
                         double progress_m) {
  assign(points, laps, speed_mps);
  leg_ = resume_leg(route_, at, progress_m);
  if (leg_ > 0) {
    leg_start_ = route_[leg_ - 1];  // on the leg's track line, not a new lead-in
    have_leg_start_ = true;
    keep_leg_start_ = true;
  }
}

void BhvWaypoint::build_route() {
  route_.clear();
  for (int lap = 0; lap < params_.laps; ++lap) {
    route_.insert(route_.end(), params_.points.begin(), params_.points.end());
  }
  leg_ = 0;
}

void BhvWaypoint::on_run_start() {
  have_leg_start_ = keep_leg_start_;  // a resumed route keeps its leg's track line
  keep_leg_start_ = false;
  last_range_m_ = -1.0;
}

helm::BehaviourOutput BhvWaypoint::tick(const helm::HelmContext& ctx, helm::UtilityGrid& grid) {
  const double x = ctx.nav.x_m;
  const double y = ctx.nav.y_m;
  if (!have_leg_start_) {
    leg_start_ = Point2{x, y};
    have_leg_start_ = true;
  }
  // Advance past every waypoint already reached.
  while (leg_ < route_.size()) {
    const Point2& next = route_[leg_];
    const double range = std::hypot(next.x_m - x, next.y_m - y);
    const bool captured = range <= params_.capture_radius_m;
    const bool slipped =
        range <= params_.slip_radius_m && last_range_m_ >= 0.0 && range > last_range_m_;
    // Past the end of the leg (beyond the perpendicular through the waypoint) and near it: a
    // hull that cannot turn inside the capture circle moves on instead of circling back.
    const double lx = next.x_m - leg_start_.x_m;
    const double ly = next.y_m - leg_start_.y_m;
    const bool passed =
        range <= params_.slip_radius_m && (x - next.x_m) * lx + (y - next.y_m) * ly >= 0.0;
    if (!captured && !slipped && !passed) {
      last_range_m_ = range;
      break;
    }
    leg_start_ = next;
    ++leg_;
    last_range_m_ = -1.0;
  }
  if (leg_ >= route_.size()) {
    mark_complete();
    return {};
  }
  // Lead point on the track line from leg_start_ to next.
  const Point2& next = route_[leg_];
  const double lx = next.x_m - leg_start_.x_m;
  const double ly = next.y_m - leg_start_.y_m;
  const double leg_length = std::hypot(lx, ly);
  double aim_x = next.x_m;
  double aim_y = next.y_m;
  if (leg_length > 1e-6) {
    const double ux = lx / leg_length;
    const double uy = ly / leg_length;
    const double along = (x - leg_start_.x_m) * ux + (y - leg_start_.y_m) * uy;
    const double aim_along = std::clamp(along + params_.lead_distance_m, 0.0, leg_length);
    if (along + params_.lead_distance_m < leg_length) {
      aim_x = leg_start_.x_m + aim_along * ux;
      aim_y = leg_start_.y_m + aim_along * uy;
    }
  }
  const double course = bearing_deg(aim_x - x, aim_y - y);
  grid.set_coupled(helm::course_peak({course, 0.0, 180.0, 0.0}),
                   helm::speed_peak({params_.speed_mps, 0.2, 1.0, 20.0}), 1.0, 1.0);
  helm::BehaviourOutput out;
  out.has_objective = true;
  out.priority_weight = params_.priority;
  return out;
}

}  // namespace convoy::behaviours
