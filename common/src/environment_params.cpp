#include "convoy/common/environment_params.h"

#include "convoy/common/validation.h"

namespace convoy {

void EnvironmentParams::validate() const {
  require_in_range("environment.current_east_mps", current_east_mps, -5.0, 5.0);
  require_in_range("environment.current_north_mps", current_north_mps, -5.0, 5.0);
  require_in_range("environment.wind_mean_speed_mps", wind_mean_speed_mps, 0.0, 40.0);
  require_finite("environment.wind_from_deg", wind_from_deg);
  require_in_range("environment.gust_speed_std_mps", gust_speed_std_mps, 0.0, 20.0);
  require_in_range("environment.gust_direction_std_deg", gust_direction_std_deg, 0.0, 180.0);
  require_positive("environment.gust_time_constant_s", gust_time_constant_s);
  require_positive("environment.air_density_kg_m3", air_density_kg_m3);
}

}  // namespace convoy
