#pragma once
// The water current and gusting wind of a mission: a description shared by the mission file
// (which sets it) and the hull physics (convoy/hull/environment.h, which acts on it), so that
// a process that only reads missions links no physics. Both are off by default.
//
// Wind is given as the direction it blows FROM (compass degrees, meteorological convention).

#include <cstdint>

#include "convoy/common/param_fields.h"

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

  template <class S, class V>
  static void fields(S& s, V&& v) {
    v("current_east_mps", s.current_east_mps, in_range(-5.0, 5.0));
    v("current_north_mps", s.current_north_mps, in_range(-5.0, 5.0));
    v("wind_mean_speed_mps", s.wind_mean_speed_mps, in_range(0.0, 40.0));
    v("wind_from_deg", s.wind_from_deg, finite());
    v("gust_speed_std_mps", s.gust_speed_std_mps, in_range(0.0, 20.0));
    v("gust_direction_std_deg", s.gust_direction_std_deg, in_range(0.0, 180.0));
    v("gust_time_constant_s", s.gust_time_constant_s, positive());
    v("air_density_kg_m3", s.air_density_kg_m3, positive());
    v("seed", s.seed);
  }
  /// Throws convoy::ConfigError naming environment.<field> and the value of the first bad one.
  void validate() const;
};

}  // namespace convoy
