#include "convoy/behaviours/op_region.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>
#include <utility>

#include "convoy/common/angles.h"
#include "convoy/common/polygon.h"
#include "convoy/common/validation.h"

namespace convoy::behaviours {

namespace {

constexpr double kBoundaryToleranceM = 1e-9;

double one_decimal(double v) {
  const double r = std::round(v * 10.0) / 10.0;
  return r == 0.0 ? 0.0 : r;  // no "-0.0"
}

std::string outside_reason(double x_m, double y_m) {
  char buf[96];
  std::snprintf(buf, sizeof buf, "outside operating region at (%.1f, %.1f)", one_decimal(x_m),
                one_decimal(y_m));
  return buf;
}

}  // namespace

bool point_in_convex_polygon(const std::vector<Point2>& polygon, double x_m, double y_m) {
  if (polygon.size() < 3 || !std::isfinite(x_m) || !std::isfinite(y_m)) return false;
  const double area2 = twice_signed_area(polygon);
  if (area2 == 0.0 || !std::isfinite(area2)) return false;
  const double winding = area2 > 0.0 ? 1.0 : -1.0;
  for (std::size_t i = 0; i < polygon.size(); ++i) {
    const Point2& a = polygon[i];
    const Point2& b = polygon[(i + 1) % polygon.size()];
    const double ex = b.x_m - a.x_m;
    const double ey = b.y_m - a.y_m;
    const double length_m = std::hypot(ex, ey);
    if (length_m == 0.0) continue;
    // Signed distance of the point from the edge's line, positive on the inner side.
    const double inward_m = winding * (ex * (y_m - a.y_m) - ey * (x_m - a.x_m)) / length_m;
    if (inward_m < -kBoundaryToleranceM) return false;
  }
  return true;
}

Point2 closest_point_on_boundary(const std::vector<Point2>& polygon, double x_m, double y_m) {
  Point2 best = polygon.front();
  double best_sq = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < polygon.size(); ++i) {
    const Point2& a = polygon[i];
    const Point2& b = polygon[(i + 1) % polygon.size()];
    const double ex = b.x_m - a.x_m;
    const double ey = b.y_m - a.y_m;
    const double len_sq = ex * ex + ey * ey;
    const double t = len_sq > 0.0
                         ? std::clamp(((x_m - a.x_m) * ex + (y_m - a.y_m) * ey) / len_sq, 0.0, 1.0)
                         : 0.0;
    const Point2 p{a.x_m + t * ex, a.y_m + t * ey};
    const double d_sq = (p.x_m - x_m) * (p.x_m - x_m) + (p.y_m - y_m) * (p.y_m - y_m);
    if (d_sq < best_sq) {
      best_sq = d_sq;
      best = p;
    }
  }
  return best;
}

BhvOpRegion::BhvOpRegion(std::string name, OpRegionParams params)
    : helm::Behaviour(std::move(name)), params_(std::move(params)) {
  params_.validate();
}

bool BhvOpRegion::contains(double x_m, double y_m) const {
  return params_.polygon.empty() || point_in_convex_polygon(params_.polygon, x_m, y_m);
}

helm::BehaviourOutput BhvOpRegion::tick(const helm::HelmContext& ctx, helm::UtilityGrid& grid) {
  helm::BehaviourOutput out;
  if (params_.polygon.empty()) return out;
  const double x = ctx.nav.x_m;
  const double y = ctx.nav.y_m;
  if (!armed_) {
    armed_ = !params_.arm_on_entry || (std::isfinite(x) && std::isfinite(y) && contains(x, y));
    if (!armed_) return out;
  }

  if (params_.mode == OpRegionMode::kAllStop) {
    if (!latched_reason_ && !contains(x, y)) latched_reason_ = outside_reason(x, y);
    out.all_stop_reason = latched_reason_;
    return out;
  }

  if (!std::isfinite(x) || !std::isfinite(y) || contains(x, y)) return out;
  const Point2 target = closest_point_on_boundary(params_.polygon, x, y);
  const double course_deg = bearing_deg(target.x_m - x, target.y_m - y);
  const double tolerance_deg = params_.recover_course_tolerance_deg;
  grid.set_coupled(
      helm::course_peak(
          {.centre = course_deg, .peak_width = tolerance_deg, .base_width = 180.0 - tolerance_deg}),
      helm::speed_peak({.centre = kRecoverSpeedMps, .base_width = kRecoverSpeedMps}), 2.0, 1.0);
  out.has_objective = true;
  out.priority_weight = params_.priority;
  return out;
}

}  // namespace convoy::behaviours
