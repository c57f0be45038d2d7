#include "convoy/auction/dubins_bid.h"

#include <cmath>

#include "convoy/common/angles.h"

namespace convoy::auction {

namespace {

constexpr double kStraightStepM = 0.5;
constexpr double kArcStepDeg = 5.0;
constexpr int kMaxSteps = 1000;

}  // namespace

DubinsBid dubins_bid(double x_m, double y_m, double heading_deg, double target_x_m,
                     double target_y_m, double turn_radius_m) {
  DubinsBid bid;
  double px = x_m;
  double py = y_m;
  const double h = deg_to_rad(heading_deg);
  const double fx = std::sin(h);  // forward unit vector
  const double fy = std::cos(h);
  // Starboard unit vector is (cos h, -sin h). The target's side picks the circle.
  const double side =
      ((target_x_m - px) * std::cos(h) - (target_y_m - py) * std::sin(h)) >= 0.0 ? 1.0 : -1.0;
  const double nx = side * std::cos(h);
  const double ny = -side * std::sin(h);
  const double r = turn_radius_m;
  // Run straight while the target sits inside the turn circle.
  for (int i = 0; i < kMaxSteps; ++i) {
    const double cx = px + r * nx;
    const double cy = py + r * ny;
    // 1 % clear of the circle: a target just on it leaves a tangent window narrower than one
    // 5 deg step, which the walk below could step over.
    if (std::hypot(target_x_m - cx, target_y_m - cy) >= 1.01 * r) break;
    px += kStraightStepM * fx;
    py += kStraightStepM * fy;
    bid.straight_lead_m += kStraightStepM;
  }
  const double cx = px + r * nx;
  const double cy = py + r * ny;
  // Walk round the circle until the segment to the target leaves the circle and points ahead:
  // (target - P) . (C - P) <= 0 and (target - P) . travel direction >= 0. The travel direction
  // at P is the tangent, (C - P) turned by 90 deg against the turn.
  double angle = std::atan2(px - cx, py - cy);  // compass-style angle of P around C
  const double step = deg_to_rad(kArcStepDeg) * side;
  for (int i = 0; i < kMaxSteps; ++i) {
    const double ex = target_x_m - px;
    const double ey = target_y_m - py;
    const double tx = -side * (cy - py);
    const double ty = side * (cx - px);
    if (ex * (cx - px) + ey * (cy - py) <= 1e-9 && ex * tx + ey * ty >= 0.0) break;
    angle += step;
    px = cx + r * std::sin(angle);
    py = cy + r * std::cos(angle);
    bid.arc_m += r * deg_to_rad(kArcStepDeg);
  }
  bid.final_m = std::hypot(target_x_m - px, target_y_m - py);
  bid.cost_m = bid.straight_lead_m + bid.arc_m + bid.final_m;
  return bid;
}

}  // namespace convoy::auction
