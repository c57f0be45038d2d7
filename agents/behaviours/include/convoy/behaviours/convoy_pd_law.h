#pragma once
// The ConvoyPD speed law (paper Eq. 2) with partial state coupling (Eq. 3 case II, Eq. 4 case
// III), as pure functions of plain numbers.
//
//   u_d = u_n + (kp1 + kp2 |r_e|) r_e + (kd1 + kd2 |u_e|) u_e
//         + sum_lead (kpc_lead r_e,q + kdc_lead u_e,q) - sum_trail (kpc_trail r_e,q + kdc_trail
//         u_e,q)
//
// r_e = range along the trail to the target - r_d (positive: lagging); u_e = the leader's speed
// embedded in the next point - own speed. Case II sums only the direct neighbours (k-1 and
// k+1); case III sums every follower ahead and behind. Neighbours' r_e enter the coupling
// saturated at +- coupling_error_limit_m.

#include <vector>

#include "convoy/behaviours/params.h"

namespace convoy::behaviours {

/// One neighbour's published errors.
struct NeighbourState {
  int rank = 0;
  double range_error_m = 0.0;
  double speed_error_mps = 0.0;
};

/// Eq. 2 alone, before clamping.
double pd_speed_mps(const ConvoyPdParams& p, double range_error_m, double speed_error_mps);

/// The coupling terms of Eq. 3 (case 2) or Eq. 4 (case 3) for follower `rank`, given its
/// fresh neighbours (followers only: rank >= 1; the caller drops stale ones). Returns 0 when
/// coupling is off.
double coupling_speed_mps(const ConvoyPdParams& p, int rank,
                          const std::vector<NeighbourState>& neighbours);

/// Final desired speed: u_d = Eq. 2 + coupling, clamped to [0, max_speed]; 0 at or inside the
/// full-stop range.
double convoy_desired_speed_mps(const ConvoyPdParams& p, double range_along_m,
                                double speed_error_mps, int rank,
                                const std::vector<NeighbourState>& neighbours);

}  // namespace convoy::behaviours
