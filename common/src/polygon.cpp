#include "convoy/common/polygon.h"

#include <cmath>

#include "convoy/common/angles.h"
#include "convoy/common/validation.h"

namespace convoy {

double twice_signed_area(const std::vector<Point2>& polygon) {
  double sum = 0.0;
  for (std::size_t i = 0; i < polygon.size(); ++i) {
    const Point2& a = polygon[i];
    const Point2& b = polygon[(i + 1) % polygon.size()];
    sum += a.x_m * b.y_m - b.x_m * a.y_m;
  }
  return sum;
}

void require_convex(const std::vector<Point2>& polygon, const std::string& key) {
  const double area2 = twice_signed_area(polygon);
  if (!(std::abs(area2) > 0.0)) {
    fail_config(key, static_cast<double>(polygon.size()), "vertices must enclose a non-zero area");
  }
  const double winding = area2 > 0.0 ? 1.0 : -1.0;
  // Edge vectors with repeated vertices dropped, so that every edge has a direction.
  std::vector<Point2> edges;
  for (std::size_t i = 0; i < polygon.size(); ++i) {
    const Point2& a = polygon[i];
    const Point2& b = polygon[(i + 1) % polygon.size()];
    if (a.x_m != b.x_m || a.y_m != b.y_m) edges.push_back({b.x_m - a.x_m, b.y_m - a.y_m});
  }
  double total_turn_rad = 0.0;
  for (std::size_t i = 0; i < edges.size(); ++i) {
    const Point2& e0 = edges[i];
    const Point2& e1 = edges[(i + 1) % edges.size()];
    const double turn_rad =
        std::atan2(e0.x_m * e1.y_m - e0.y_m * e1.x_m, e0.x_m * e1.x_m + e0.y_m * e1.y_m);
    if (winding * turn_rad < 0.0 || std::abs(turn_rad) > kPi - 1e-9) {
      fail_config(key + "[" + std::to_string((i + 1) % polygon.size()) + "]", rad_to_deg(turn_rad),
                  "turn (deg) against the winding: polygon must be convex");
    }
    total_turn_rad += turn_rad;
  }
  // A star polygon turns the same way everywhere but winds more than once.
  if (std::abs(std::abs(total_turn_rad) - 2.0 * kPi) > 1e-6) {
    fail_config(key, rad_to_deg(total_turn_rad),
                "total turn (deg) must be 360: polygon must wind once");
  }
}

}  // namespace convoy
