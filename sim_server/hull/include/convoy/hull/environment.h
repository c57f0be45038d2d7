#pragma once
// Environment acting on every hull: a uniform water current and a uniform wind whose speed and
// direction gust as seeded first-order Gauss-Markov processes (EnvironmentParams, in
// convoy/common/environment_params.h). Both are off by default.
//
// The current drifts hulls: hydrodynamic forces act on the velocity through the water, while
// position integrates velocity over ground. Wind is expressed as the direction it blows FROM
// (compass degrees, meteorological convention).

#include <cstdint>

#include "convoy/common/environment_params.h"
#include "convoy/common/seeded_rng.h"

namespace convoy::hull {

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
