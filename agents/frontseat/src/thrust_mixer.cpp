#include "convoy/frontseat/thrust_mixer.h"

#include <algorithm>
#include <cmath>

namespace convoy::frontseat {

ThrusterPair mix_thrust(double thrust_pct, double mix) {
  if (!std::isfinite(thrust_pct) || !std::isfinite(mix)) return {};
  const double t = std::clamp(thrust_pct, 0.0, 100.0);
  const double m = std::clamp(mix, -1.0, 1.0);
  const double delta = 0.5 * t * m;
  return {std::clamp(t + delta, 0.0, 100.0), std::clamp(t - delta, 0.0, 100.0)};
}

}  // namespace convoy::frontseat
