#include "convoy/agent/avoidance_exemptions.h"

#include <algorithm>
#include <cmath>

#include "convoy/common/angles.h"

namespace convoy::agent {

namespace {

int rank_in(const std::vector<std::string>& chain, const std::string& name) {
  const auto it = std::find(chain.begin(), chain.end(), name);
  return it == chain.end() ? -1 : static_cast<int>(it - chain.begin());
}

}  // namespace

std::vector<std::string> avoidance_exemptions(
    const ExemptionContext& ctx, const std::map<std::string, helm::Contact>& contacts) {
  std::vector<std::string> out;
  if (!ctx.target.empty()) out.push_back(ctx.target);
  const int own_rank = rank_in(ctx.chain, ctx.self);
  for (const auto& [name, c] : contacts) {
    if (name == ctx.target || name == ctx.self) continue;
    if (!std::isfinite(c.x_m) || !std::isfinite(c.y_m) || !std::isfinite(c.heading_deg)) continue;
    const double range_m = std::hypot(c.x_m - ctx.x_m, c.y_m - ctx.y_m);
    if (!(range_m > ctx.min_range_m)) continue;
    const double off_deg =
        std::abs(wrap_deg_180(bearing_deg(c.x_m - ctx.x_m, c.y_m - ctx.y_m) - ctx.heading_deg));
    if (name == ctx.follower && off_deg > 90.0) {
      out.push_back(name);
      continue;
    }
    if (!ctx.leave_column || !ctx.on_trail || own_rank < 0) continue;
    const int rank = rank_in(ctx.chain, name);
    if (rank < 0) continue;
    const bool same_way =
        std::abs(wrap_deg_180(c.heading_deg - ctx.heading_deg)) < kColumnHeadingDeg;
    const bool ahead = rank < own_rank && off_deg < kColumnBearingDeg;
    const bool astern = rank > own_rank && off_deg > 180.0 - kColumnBearingDeg;
    if (same_way && (ahead || astern)) out.push_back(name);
  }
  return out;
}

}  // namespace convoy::agent
