#include "convoy/behaviours/convoy_pd_law.h"

#include <algorithm>
#include <cmath>

namespace convoy::behaviours {

double pd_speed_mps(const ConvoyPdParams& p, double r_e, double u_e) {
  return p.nominal_speed_mps + (p.kp1 + p.kp2 * std::abs(r_e)) * r_e +
         (p.kd1 + p.kd2 * std::abs(u_e)) * u_e;
}

double coupling_speed_mps(const ConvoyPdParams& p, int rank,
                          const std::vector<NeighbourState>& neighbours) {
  if (!p.coupling) return 0.0;
  double lead = 0.0;
  double trail = 0.0;
  for (const NeighbourState& n : neighbours) {
    if (n.rank < 1 || n.rank == rank) continue;
    const bool adjacent = n.rank == rank - 1 || n.rank == rank + 1;
    if (p.coupling_case == 2 && !adjacent) continue;
    const double r_e =
        std::clamp(n.range_error_m, -p.coupling_error_limit_m, p.coupling_error_limit_m);
    if (n.rank < rank) {
      lead += p.kpc_lead * r_e + p.kdc_lead * n.speed_error_mps;
    } else {
      trail += p.kpc_trail * r_e + p.kdc_trail * n.speed_error_mps;
    }
  }
  return lead - trail;
}

double convoy_desired_speed_mps(const ConvoyPdParams& p, double range_along_m,
                                double speed_error_mps, int rank,
                                const std::vector<NeighbourState>& neighbours) {
  if (range_along_m <= p.full_stop_range_m) return 0.0;
  const double r_e = range_along_m - p.ideal_range_m;
  const double u = pd_speed_mps(p, r_e, speed_error_mps) + coupling_speed_mps(p, rank, neighbours);
  return std::clamp(u, 0.0, p.max_speed_mps);
}

}  // namespace convoy::behaviours
