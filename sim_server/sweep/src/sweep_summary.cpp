#include "convoy/sweep/sweep_summary.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace convoy::sweep {

namespace {

double percentile_sorted(const std::vector<double>& sorted, double p) {
  const double at = p * static_cast<double>(sorted.size() - 1);
  const auto lo = static_cast<std::size_t>(std::floor(at));
  const std::size_t hi = std::min(lo + 1, sorted.size() - 1);
  return sorted[lo] + (at - static_cast<double>(lo)) * (sorted[hi] - sorted[lo]);
}

/// Up to `count` indices of `members`, ordered by key (failed runs first, then ascending).
std::vector<std::size_t> lowest(const std::vector<CellResult>& results,
                                std::vector<std::size_t> members, std::size_t count,
                                double CellResult::*key) {
  std::stable_sort(members.begin(), members.end(), [&](std::size_t a, std::size_t b) {
    const bool fa = !results[a].error.empty(), fb = !results[b].error.empty();
    if (fa != fb) return fa;
    return results[a].*key < results[b].*key;
  });
  if (members.size() > count) members.resize(count);
  return members;
}

}  // namespace

Stats stats_of(std::vector<double> values) {
  Stats s;
  const auto finite_end =
      std::partition(values.begin(), values.end(), [](double v) { return std::isfinite(v); });
  s.non_finite = static_cast<std::size_t>(values.end() - finite_end);
  values.erase(finite_end, values.end());
  s.n = values.size();
  if (values.empty()) return s;
  std::sort(values.begin(), values.end());
  s.mean = std::accumulate(values.begin(), values.end(), 0.0) / static_cast<double>(s.n);
  s.min = values.front();
  s.max = values.back();
  s.p5 = percentile_sorted(values, 0.05);
  s.p50 = percentile_sorted(values, 0.50);
  s.p95 = percentile_sorted(values, 0.95);
  return s;
}

std::vector<PolicySummary> summarize(const std::vector<CellResult>& results, std::size_t worst) {
  std::vector<behaviours::Policy> order;
  for (const CellResult& r : results) {
    if (std::find(order.begin(), order.end(), r.cell.policy) == order.end()) {
      order.push_back(r.cell.policy);
    }
  }
  std::vector<PolicySummary> out;
  for (behaviours::Policy p : order) {
    PolicySummary s;
    s.policy = p;
    s.separation_histogram.assign(std::size(kSeparationBinEdgesM) + 1, 0);
    std::vector<std::size_t> members;
    std::vector<double> ptic, is, it, sep, ratio, formed_ratio;
    for (std::size_t i = 0; i < results.size(); ++i) {
      const CellResult& r = results[i];
      if (r.cell.policy != p) continue;
      ++s.cells;
      members.push_back(i);
      if (!r.error.empty()) {
        ++s.failed;
        continue;
      }
      if (!r.formed) ++s.not_formed;
      ptic.push_back(r.ptic_all);
      is.push_back(r.I_s);
      it.push_back(r.I_t);
      sep.push_back(r.min_separation_m);
      ratio.push_back(r.max_string_ratio);
      formed_ratio.push_back(r.max_formed_string_ratio);
      s.collisions += r.collisions;
      if (r.collisions > 0) ++s.cells_with_collision;
      if (r.min_separation_m < kNearMissM) ++s.near_misses;
      std::size_t bin = 0;
      while (bin < std::size(kSeparationBinEdgesM) &&
             r.min_separation_m >= kSeparationBinEdgesM[bin]) {
        ++bin;
      }
      ++s.separation_histogram[bin];
    }
    s.ptic_all = stats_of(ptic);
    s.I_s = stats_of(is);
    s.I_t = stats_of(it);
    s.min_separation_m = stats_of(sep);
    s.max_string_ratio = stats_of(ratio);
    s.max_formed_string_ratio = stats_of(formed_ratio);
    s.worst_ptic = lowest(results, members, worst, &CellResult::ptic_all);
    s.worst_separation = lowest(results, members, worst, &CellResult::min_separation_m);
    out.push_back(std::move(s));
  }
  return out;
}

}  // namespace convoy::sweep
