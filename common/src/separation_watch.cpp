#include "convoy/common/separation_watch.h"

#include <cmath>
#include <limits>
#include <stdexcept>
#include <utility>

namespace convoy {

SeparationWatch::SeparationWatch(std::vector<std::string> names, double collision_distance_m)
    : names_(std::move(names)), collision_distance_m_(collision_distance_m) {
  if (!(collision_distance_m >= 0.0) || !std::isfinite(collision_distance_m)) {
    throw std::invalid_argument("separation: collision_distance_m = " +
                                std::to_string(collision_distance_m) + ": must be finite and >= 0");
  }
  const std::size_t n = names_.size();
  in_collision_.assign(n < 2 ? 0 : n * (n - 1) / 2, false);
  open_event_.assign(in_collision_.size(), 0);
  summary_.min_separation_m = std::numeric_limits<double>::infinity();
}

void SeparationWatch::add(double t_s, const std::vector<Point2>& positions) {
  if (positions.size() != names_.size()) {
    throw std::invalid_argument("separation: " + std::to_string(positions.size()) +
                                " positions for " + std::to_string(names_.size()) + " hulls");
  }
  std::size_t pair = 0;
  for (std::size_t a = 0; a < positions.size(); ++a) {
    for (std::size_t b = a + 1; b < positions.size(); ++b, ++pair) {
      const double d =
          std::hypot(positions[a].x_m - positions[b].x_m, positions[a].y_m - positions[b].y_m);
      if (!std::isfinite(d)) {
        in_collision_[pair] = false;
        continue;
      }
      if (d < summary_.min_separation_m) {
        summary_.min_separation_m = d;
        summary_.min_separation_t_s = t_s;
        summary_.closest_a = names_[a];
        summary_.closest_b = names_[b];
      }
      const bool colliding = d < collision_distance_m_;
      if (colliding && !in_collision_[pair]) {
        ++summary_.collisions;
        open_event_[pair] = summary_.collision_events.size();
        summary_.collision_events.push_back({t_s, t_s, names_[a], names_[b], d});
      } else if (colliding) {
        CollisionEvent& e = summary_.collision_events[open_event_[pair]];
        e.end_s = t_s;
        e.min_separation_m = std::min(e.min_separation_m, d);
      }
      in_collision_[pair] = colliding;
    }
  }
}

}  // namespace convoy
