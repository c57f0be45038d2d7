#pragma once
// Environment acting on every hull: a uniform water current and a uniform wind whose speed and
// direction gust as seeded first-order Gauss-Markov processes. Both are off by default.
//
// The current drifts hulls: hydrodynamic forces act on the velocity through the water, while
// position integrates velocity over ground. Wind is expressed as the direction it blows FROM
// (compass degrees, meteorological convention).

#include <cstdint>

#include "convoy/common/seeded_rng.h"

namespace convoy::hull {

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

  /// Throws convoy::ConfigError naming the key and value of the first bad field.
  void validate() const;
};

/// Wind and current at one instant, in world coordinates (east, north).
struct EnvironmentSample {
  double current_east_mps = 0.0;
  double current_north_mps = 0.0;
  double wind_east_mps = 0.0;  ///< velocity of the air (where it blows TO)
  double wind_north_mps = 0.0;
  double air_density_kg_m3 = 1.225;
};

/// Owns the gust state. advance() moves it by dt; the same seed gives the same gusts.
class Environment {
 public:
  explicit Environment(const EnvironmentParams& params);  ///< validates params

  /// Advances the gust processes by dt_s (exact discretisation, any dt > 0).
  void advance(double dt_s);

  /// The environment now; held constant over one integration step.
  const EnvironmentSample& sample() const { return sample_; }

  double wind_speed_mps() const;
  const EnvironmentParams& params() const { return params_; }

 private:
  void update_sample();

  EnvironmentParams params_;
  SeededRng rng_;
  double gust_speed_mps_ = 0.0;
  double gust_direction_deg_ = 0.0;
  EnvironmentSample sample_;
};

}  // namespace convoy::hull
