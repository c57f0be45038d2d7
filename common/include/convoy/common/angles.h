#pragma once
// Angle conventions used everywhere in the project.
//
// World frame: x east, y north (metres). Headings and courses are compass angles in degrees,
// clockwise from north (+y), so a heading of 90 deg points along +x. Body frame: u forward,
// v to starboard, r positive when the heading increases (turning to starboard).

namespace convoy {

inline constexpr double kPi = 3.14159265358979323846;

constexpr double deg_to_rad(double deg) {
  return deg * kPi / 180.0;
}
constexpr double rad_to_deg(double rad) {
  return rad * 180.0 / kPi;
}

/// Wraps an angle in degrees to (-180, 180]. Non-finite input is returned unchanged.
double wrap_deg_180(double angle_deg);

/// Wraps an angle in degrees to [0, 360). Non-finite input is returned unchanged.
double wrap_deg_360(double angle_deg);

/// Wraps an angle in radians to (-pi, pi].
double wrap_rad_pi(double angle_rad);

/// Compass bearing in degrees [0, 360) of the vector (dx east, dy north); 0 for a zero vector.
double bearing_deg(double dx_m, double dy_m);

}  // namespace convoy
