#pragma once
// What a sweep measured per cell, and its summary per policy: spread of PTIC(all), I_s and
// I_t, collisions, the distribution of minimum separation and the worst cells. Pure code.

#include <cstddef>
#include <string>
#include <vector>

#include "convoy/sweep/sweep_matrix.h"

namespace convoy::sweep {

/// Closer than this counts against the sweep's safety floor (a near miss), collision or not.
inline constexpr double kNearMissM = 2.0;
/// Upper edges of the minimum-separation histogram's bins; the last bin is open.
inline constexpr double kSeparationBinEdgesM[] = {1.0, 2.0, 3.0, 4.0};

struct CellResult {
  Cell cell;
  std::string error;  ///< non-empty: the run failed (no figures)
  bool formed = false;
  double ptic_all = 0.0;
  double I_s = 0.0;  ///< mean over the followers
  double I_t = 0.0;
  int collisions = 0;
  double min_separation_m = 0.0;
  double min_separation_t_s = 0.0;  ///< when, sim s
  std::string closest_pair;         ///< "a-b"
  double max_string_ratio = 0.0;    ///< worst string stability ratio over k >= 2
  /// The same once the convoy has formed (FollowerMetrics::formed_string_stability_ratio).
  double max_formed_string_ratio = 0.0;
  double wall_s = 0.0;
};

/// Spread of one figure over cells. Percentiles interpolate linearly between order statistics
/// (p of n sorted values sits at index p (n - 1)). Non-finite values are counted, not used.
struct Stats {
  std::size_t n = 0;
  std::size_t non_finite = 0;
  double mean = 0.0, min = 0.0, p5 = 0.0, p50 = 0.0, p95 = 0.0, max = 0.0;
};

/// values sorted or not; all zero with n = 0 when none is finite.
Stats stats_of(std::vector<double> values);

struct PolicySummary {
  behaviours::Policy policy = behaviours::Policy::kPdPsc;
  std::size_t cells = 0;
  std::size_t failed = 0;  ///< runs that threw
  std::size_t not_formed = 0;
  Stats ptic_all, I_s, I_t, min_separation_m, max_string_ratio, max_formed_string_ratio;
  int collisions = 0;  ///< summed over cells
  std::size_t cells_with_collision = 0;
  std::size_t near_misses = 0;                    ///< cells whose minimum separation < kNearMissM
  std::vector<std::size_t> separation_histogram;  ///< per bin of kSeparationBinEdgesM, + open
  std::vector<std::size_t> worst_ptic;            ///< indices into the results, lowest PTIC first
  std::vector<std::size_t> worst_separation;      ///< closest first
};

/// One summary per policy, in the order policies first appear in results; the worst lists hold
/// up to `worst` cells each (failed runs first).
std::vector<PolicySummary> summarize(const std::vector<CellResult>& results, std::size_t worst = 5);

}  // namespace convoy::sweep
