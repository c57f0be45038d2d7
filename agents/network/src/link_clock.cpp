#include "convoy/network/link_clock.h"

#include <algorithm>
#include <cmath>

namespace convoy::network {

void LinkClock::update(double sim_s, double warp, double wall_s) {
  if (!std::isfinite(sim_s) || !std::isfinite(warp) || warp <= 0.0 || !std::isfinite(wall_s)) {
    return;
  }
  link_s(wall_s);  // bank the link time run at the old warp
  have_sample_ = true;
  sim_at_sample_ = sim_s;
  wall_at_sample_ = wall_s;
  warp_ = warp;
}

double LinkClock::sim_s(double wall_s) const {
  if (!have_sample_) return 0.0;
  const double ahead_s = std::clamp(wall_s - wall_at_sample_, 0.0, 1.0);
  return sim_at_sample_ + ahead_s * warp_;
}

double LinkClock::link_s(double wall_s) {
  if (!started_) {
    started_ = true;
    wall_ref_ = wall_s;
  }
  if (wall_s > wall_ref_) {
    link_at_wall_ += (wall_s - wall_ref_) * warp_;
    wall_ref_ = wall_s;
  }
  return link_at_wall_;
}

}  // namespace convoy::network
