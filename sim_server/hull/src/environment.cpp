#include "convoy/hull/environment.h"

#include <algorithm>
#include <cmath>

#include "convoy/common/angles.h"
#include "convoy/common/validation.h"

namespace convoy::hull {

Environment::Environment(const EnvironmentParams& params) : params_(params), rng_(params.seed) {
  params_.validate();
  update_sample();
}

void Environment::advance(double dt_s) {
  if (params_.wind_mean_speed_mps <= 0.0 || !(dt_s > 0.0)) return;
  // Exact update of an Ornstein-Uhlenbeck process: the stationary std stays the configured one
  // whatever the step.
  const double decay = std::exp(-dt_s / params_.gust_time_constant_s);
  const double noise = std::sqrt(1.0 - decay * decay);
  gust_speed_mps_ = gust_speed_mps_ * decay + params_.gust_speed_std_mps * noise * rng_.normal();
  gust_direction_deg_ =
      gust_direction_deg_ * decay + params_.gust_direction_std_deg * noise * rng_.normal();
  update_sample();
}

double Environment::wind_speed_mps() const {
  return std::max(0.0, params_.wind_mean_speed_mps + gust_speed_mps_);
}

void Environment::update_sample() {
  sample_.current_east_mps = params_.current_east_mps;
  sample_.current_north_mps = params_.current_north_mps;
  sample_.air_density_kg_m3 = params_.air_density_kg_m3;
  const double speed = params_.wind_mean_speed_mps > 0.0 ? wind_speed_mps() : 0.0;
  const double from_rad = deg_to_rad(params_.wind_from_deg + gust_direction_deg_);
  // Air moves toward the opposite of where it comes from.
  sample_.wind_east_mps = -speed * std::sin(from_rad);
  sample_.wind_north_mps = -speed * std::cos(from_rad);
}

}  // namespace convoy::hull
