#include "convoy/metrics/trail_projection.h"

#include <algorithm>
#include <cmath>
#include <optional>

#include "convoy/common/angles.h"

namespace convoy::metrics {
namespace {

// Squared distances within this of each other count as a tie.
constexpr double kTieEpsilon_m2 = 1e-12;
// Skipped trail is farther than the best by at least this, so skipping never breaks a tie.
constexpr double kSkipMargin_m = 1e-6;

}  // namespace

LeaderTrail::LeaderTrail(double x_m, double y_m, double heading_deg, double speed_mps) {
  const double h = deg_to_rad(heading_deg);
  back_x_ = -std::sin(h);
  back_y_ = -std::cos(h);
  vertices_.push_back({x_m, y_m, 0.0, speed_mps});
}

void LeaderTrail::extend(double x_m, double y_m, double speed_mps) {
  const Vertex& last = vertices_[vertices_.size() - (has_tail_ ? 2 : 1)];
  const double d = std::hypot(x_m - last.x_m, y_m - last.y_m);
  const Vertex v{x_m, y_m, last.arc_m + d, speed_mps};
  if (has_tail_) {
    vertices_.back() = v;
  } else {
    vertices_.push_back(v);
  }
  has_tail_ = d < kMinVertexSpacing_m;
}

double LeaderTrail::end_arc_m() const {
  return vertices_.back().arc_m;
}

int LeaderTrail::vertex_count() const {
  return static_cast<int>(vertices_.size());
}

LeaderTrail::Hit LeaderTrail::hit_on_ray(double x_m, double y_m) const {
  const Vertex& start = vertices_.front();
  const double dx = x_m - start.x_m;
  const double dy = y_m - start.y_m;
  const double behind_m = std::max(0.0, dx * back_x_ + dy * back_y_);
  const double ex = dx - behind_m * back_x_;
  const double ey = dy - behind_m * back_y_;
  return {-1, behind_m, ex * ex + ey * ey};
}

LeaderTrail::Hit LeaderTrail::hit_on_segment(double x_m, double y_m, int j) const {
  const Vertex& a = vertices_[j];
  const Vertex& b = vertices_[j + 1];
  const double sx = b.x_m - a.x_m;
  const double sy = b.y_m - a.y_m;
  const double px = x_m - a.x_m;
  const double py = y_m - a.y_m;
  const double dot = px * sx + py * sy;
  const double len2 = sx * sx + sy * sy;
  // Divide only for an interior foot: most segments of a window end at a vertex.
  double f = 0.0;
  if (dot >= len2) {
    f = 1.0;
  } else if (dot > 0.0) {
    f = dot / len2;
  }
  const double ex = px - f * sx;
  const double ey = py - f * sy;
  return {j, f, ex * ex + ey * ey};
}

double LeaderTrail::arc_of(const Hit& h) const {
  if (h.segment < 0) return -h.fraction;
  const double a = vertices_[h.segment].arc_m;
  return a + h.fraction * (vertices_[h.segment + 1].arc_m - a);
}

TrailProjection LeaderTrail::to_projection(const Hit& h) const {
  return {h.segment, h.segment < 0 ? 0.0 : h.fraction, arc_of(h), std::sqrt(h.distance2_m2)};
}

TrailProjection LeaderTrail::project_global(double x_m, double y_m) const {
  Hit best = hit_on_ray(x_m, y_m);
  const int segments = vertex_count() - 1;
  for (int j = 0; j < segments; ++j) {
    const Hit h = hit_on_segment(x_m, y_m, j);
    if (h.distance2_m2 < best.distance2_m2 - kTieEpsilon_m2) best = h;
  }
  return to_projection(best);
}

bool LeaderTrail::agrees(const Hit& h, double east, double north) const {
  if (h.segment < 0) return -back_x_ * east - back_y_ * north >= 0.0;
  const Vertex& a = vertices_[h.segment];
  const Vertex& b = vertices_[h.segment + 1];
  return (b.x_m - a.x_m) * east + (b.y_m - a.y_m) * north >= 0.0;
}

TrailProjection LeaderTrail::project_near(double x_m, double y_m, const TrailProjection& previous,
                                          double behind_m, double ahead_m,
                                          std::optional<double> heading_deg) const {
  const double lo = previous.arc_m - std::max(0.0, behind_m);
  const double hi = previous.arc_m + std::max(0.0, ahead_m);
  const int segments = vertex_count() - 1;
  const int start = std::clamp(previous.segment, -1, segments - 1);
  const bool gate = heading_deg.has_value() && std::isfinite(*heading_deg);
  const double east = gate ? std::sin(deg_to_rad(*heading_deg)) : 0.0;
  const double north = gate ? std::cos(deg_to_rad(*heading_deg)) : 0.0;

  // One scan of the window; `gated`: only segments within 90 deg of the heading count.
  const auto scan = [&](bool gated, Hit& best) {
    bool found = false;
    double best_m = 0.0;        // distance of best
    double best_shift_m = 0.0;  // |arc - previous arc| of best, for ties
    const auto consider = [&](const Hit& h) {
      if (gated && !agrees(h, east, north)) return;
      if (found && h.distance2_m2 > best.distance2_m2 + kTieEpsilon_m2) return;
      const double shift_m = std::abs(arc_of(h) - previous.arc_m);
      if (found && h.distance2_m2 >= best.distance2_m2 - kTieEpsilon_m2 &&
          shift_m >= best_shift_m) {
        return;
      }
      best = h;
      best_m = std::sqrt(h.distance2_m2);
      best_shift_m = shift_m;
      found = true;
    };
    // A chord is never longer than its arc, so every trail point within arc g of vertex v is
    // at least |P - v| - g from P: the stretch with g < |P - v| - best can be skipped (only
    // once there is a best: a gated scan may meet no candidate for a while).
    const auto skippable_m = [&](const Vertex& v) {
      if (!found) return -1.0;
      return std::hypot(x_m - v.x_m, y_m - v.y_m) - best_m - kSkipMargin_m;
    };
    const auto arc_less = [](const Vertex& v, double arc_m) { return v.arc_m < arc_m; };
    const auto less_arc = [](double arc_m, const Vertex& v) { return arc_m < v.arc_m; };
    const auto first = vertices_.begin();

    // Backwards from the previous segment while the segment ends at or after lo.
    for (int j = start; j >= 0 && vertices_[j + 1].arc_m >= lo;) {
      consider(hit_on_segment(x_m, y_m, j));
      const double gap_m = skippable_m(vertices_[j]);
      if (gap_m > 0.0) {
        // Next: the segment that starts at or before arc(j) - gap.
        const auto it = std::upper_bound(first, first + j, vertices_[j].arc_m - gap_m, less_arc);
        j = static_cast<int>(it - first) - 1;
      } else {
        --j;
      }
    }
    if (lo <= 0.0) consider(hit_on_ray(x_m, y_m));
    // Forwards while the segment starts at or before hi.
    for (int j = std::max(start + 1, 0); j < segments && vertices_[j].arc_m <= hi;) {
      consider(hit_on_segment(x_m, y_m, j));
      const double gap_m = skippable_m(vertices_[j + 1]);
      if (gap_m > 0.0) {
        // Next: the segment that ends at or after arc(j + 1) + gap.
        const auto it = std::lower_bound(first + j + 1, vertices_.end(),
                                         vertices_[j + 1].arc_m + gap_m, arc_less);
        j = std::max(j + 1, static_cast<int>(it - first) - 1);
      } else {
        ++j;
      }
    }
    return found;
  };
  Hit best{};
  if (gate && scan(true, best)) return to_projection(best);
  // The window holds the previous segment unless a zero-width window meets a tail that moved
  // back; keep that segment then.
  if (!scan(false, best)) {
    best = start < 0 ? hit_on_ray(x_m, y_m) : hit_on_segment(x_m, y_m, start);
  }
  return to_projection(best);
}

std::optional<TrailProjection> LeaderTrail::project_within(
    double x_m, double y_m, double max_distance_m, double near_arc_m,
    std::optional<double> heading_deg) const {
  const bool gate = heading_deg.has_value() && std::isfinite(*heading_deg);
  const double east = gate ? std::sin(deg_to_rad(*heading_deg)) : 0.0;
  const double north = gate ? std::cos(deg_to_rad(*heading_deg)) : 0.0;
  const double max2_m2 = max_distance_m * max_distance_m;
  // A stretch is a run of consecutive parts (ray, segments) within the distance; each offers
  // its closest point (and its closest point on a part that agrees with the heading).
  std::optional<Hit> best, best_gated;  // over stretches: arc nearest near_arc_m
  std::optional<Hit> run, run_gated;    // the current stretch: closest
  const auto nearer_arc = [&](const Hit& h, const std::optional<Hit>& than) {
    return !than || std::abs(arc_of(h) - near_arc_m) < std::abs(arc_of(*than) - near_arc_m);
  };
  const auto end_run = [&] {
    if (run && nearer_arc(*run, best)) best = run;
    if (run_gated && nearer_arc(*run_gated, best_gated)) best_gated = run_gated;
    run.reset();
    run_gated.reset();
  };
  const auto consider = [&](const Hit& h) {
    if (h.distance2_m2 > max2_m2) {
      end_run();
      return;
    }
    if (!run || h.distance2_m2 < run->distance2_m2) run = h;
    if (gate && agrees(h, east, north) &&
        (!run_gated || h.distance2_m2 < run_gated->distance2_m2)) {
      run_gated = h;
    }
  };
  consider(hit_on_ray(x_m, y_m));
  for (int j = 0; j + 1 < vertex_count(); ++j) consider(hit_on_segment(x_m, y_m, j));
  end_run();
  if (best_gated) return to_projection(*best_gated);
  if (best) return to_projection(*best);
  return std::nullopt;
}

double LeaderTrail::speed_at(const TrailProjection& p) const {
  if (p.segment < 0) return vertices_.front().speed_mps;
  const Vertex& a = vertices_[p.segment];
  const Vertex& b = vertices_[p.segment + 1];
  return a.speed_mps + p.fraction * (b.speed_mps - a.speed_mps);
}

}  // namespace convoy::metrics
