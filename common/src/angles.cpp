#include "convoy/common/angles.h"

#include <cmath>

namespace convoy {

double wrap_deg_180(double angle_deg) {
  if (!std::isfinite(angle_deg)) return angle_deg;
  double a = std::fmod(angle_deg, 360.0);  // (-360, 360)
  if (a > 180.0) a -= 360.0;
  if (a <= -180.0) a += 360.0;
  return a;
}

double wrap_deg_360(double angle_deg) {
  if (!std::isfinite(angle_deg)) return angle_deg;
  double a = std::fmod(angle_deg, 360.0);
  if (a < 0.0) a += 360.0;
  // fmod of a tiny negative number plus 360 can round to exactly 360.
  return a >= 360.0 ? 0.0 : a;
}

double wrap_rad_pi(double angle_rad) {
  if (!std::isfinite(angle_rad)) return angle_rad;
  double a = std::fmod(angle_rad, 2.0 * kPi);
  if (a > kPi) a -= 2.0 * kPi;
  if (a <= -kPi) a += 2.0 * kPi;
  return a;
}

double bearing_deg(double dx_m, double dy_m) {
  if (dx_m == 0.0 && dy_m == 0.0) return 0.0;
  return wrap_deg_360(rad_to_deg(std::atan2(dx_m, dy_m)));
}

}  // namespace convoy
