#pragma once
// The water current and gusting wind of a mission: a description shared by the mission file
// (which sets it) and the hull physics (convoy/hull/environment.h, which acts on it), so that
// a process that only reads missions links no physics. Both are off by default.
//
// Wind is given as the direction it blows FROM (compass degrees, meteorological convention).

#include <cstdint>

namespace convoy {

struct EnvironmentParams {
  double current_east_mps = 0.0;
  double current_north_mps = 0.0;
  double wind_mean_speed_mps = 0.0;     ///< 0 turns wind (and gusts) off
  double wind_from_deg = 0.0;           ///< compass direction the wind blows from
  double gust_speed_std_mps = 0.0;      ///< stationary std dev of the speed gust process
  double gust_direction_std_deg = 0.0;  ///< stationary std dev of the direction process
  double gust_time_constant_s = 5.0;    ///< correlation time of both gust processes
  double air_density_kg_m3 = 1.225;
  std::uint64_t seed = 1;

  /// Throws convoy::ConfigError naming environment.<field> and the value of the first bad one.
  void validate() const;
};

}  // namespace convoy
