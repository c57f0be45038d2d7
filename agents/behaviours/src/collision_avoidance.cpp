#include "convoy/behaviours/collision_avoidance.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <utility>

#include "convoy/common/angles.h"

namespace convoy::behaviours {

namespace {

using helm::kCourseCount;
using helm::kSpeedCount;

/// Unit velocity (east, north) of every course of the domain, computed once; single
/// precision like the rest of the cell loop.
struct CourseUnits {
  std::array<float, kCourseCount> east{};
  std::array<float, kCourseCount> north{};
};

const CourseUnits& course_units() {
  static const CourseUnits table = [] {
    CourseUnits t;
    for (std::size_t c = 0; c < t.east.size(); ++c) {
      const double rad = deg_to_rad(helm::course_of(static_cast<int>(c)));
      t.east[c] = static_cast<float>(std::sin(rad));
      t.north[c] = static_cast<float>(std::cos(rad));
    }
    return t;
  }();
  return table;
}

/// Squared CPA distance; horizon_s must be >= 0.
inline double cpa_squared(double px, double py, double vx, double vy, double horizon_s) {
  const double vv = vx * vx + vy * vy;
  double t = 0.0;
  if (vv > 0.0) t = std::clamp(-(px * vx + py * vy) / vv, 0.0, horizon_s);
  const double dx = px + vx * t;
  const double dy = py + vy * t;
  return dx * dx + dy * dy;
}

double usable_horizon(double horizon_s) {
  return horizon_s > 0.0 ? horizon_s : 0.0;
}

bool usable(const helm::Contact& k) {
  return std::isfinite(k.x_m) && std::isfinite(k.y_m) && std::isfinite(k.heading_deg) &&
         std::isfinite(k.speed_mps) && std::isfinite(k.stamp_s) && k.speed_mps >= 0.0;
}

}  // namespace

double relative_cpa_distance_m(double rel_x_m, double rel_y_m, double rel_vx_mps, double rel_vy_mps,
                               double horizon_s) {
  return std::sqrt(
      cpa_squared(rel_x_m, rel_y_m, rel_vx_mps, rel_vy_mps, usable_horizon(horizon_s)));
}

double cpa_distance_m(const Track& own, const Track& contact, double horizon_s) {
  const double own_rad = deg_to_rad(own.course_deg);
  const double contact_rad = deg_to_rad(contact.course_deg);
  const double vx = contact.speed_mps * std::sin(contact_rad) - own.speed_mps * std::sin(own_rad);
  const double vy = contact.speed_mps * std::cos(contact_rad) - own.speed_mps * std::cos(own_rad);
  return relative_cpa_distance_m(contact.x_m - own.x_m, contact.y_m - own.y_m, vx, vy, horizon_s);
}

BhvCollisionAvoidance::BhvCollisionAvoidance(std::string name, CollisionAvoidanceParams params)
    : helm::Behaviour(std::move(name)),
      params_(std::move(params)),
      closest_range_m_(std::numeric_limits<double>::infinity()) {
  params_.validate();
  active_.reserve(16);
  tracked_.reserve(16);
  course_units();  // build the table here rather than on the first tick
}

void BhvCollisionAvoidance::on_run_start() {
  tracked_.clear();
}
void BhvCollisionAvoidance::on_idle() {
  tracked_.clear();
}

bool BhvCollisionAvoidance::tracking(std::string_view contact_name) const {
  return std::any_of(tracked_.begin(), tracked_.end(),
                     [&](const Tracked& t) { return t.name == contact_name; });
}

helm::BehaviourOutput BhvCollisionAvoidance::tick(const helm::HelmContext& ctx,
                                                  helm::UtilityGrid& grid) {
  active_.clear();
  closest_range_m_ = std::numeric_limits<double>::infinity();
  const double own_x = ctx.nav.x_m;
  const double own_y = ctx.nav.y_m;
  if (!std::isfinite(own_x) || !std::isfinite(own_y) || ctx.contacts == nullptr) {
    tracked_.clear();
    return {};
  }

  for (Tracked& t : tracked_) t.seen = false;
  for (const helm::Contact& k : *ctx.contacts) {
    if (!usable(k)) continue;
    if (std::find(ignored_.begin(), ignored_.end(), k.name) != ignored_.end()) continue;
    const double age_s = ctx.time_s - k.stamp_s;
    if (!(age_s <= params_.contact_timeout_s)) continue;  // also catches a non-finite time
    const double rad = deg_to_rad(k.heading_deg);
    const double vx = k.speed_mps * std::sin(rad);
    const double vy = k.speed_mps * std::cos(rad);
    const double dt_s = std::max(age_s, 0.0);
    const double rel_x = k.x_m + vx * dt_s - own_x;
    const double rel_y = k.y_m + vy * dt_s - own_y;
    const double range_m = std::hypot(rel_x, rel_y);
    if (range_m > params_.completed_range_m) continue;

    auto it = std::find_if(tracked_.begin(), tracked_.end(),
                           [&](const Tracked& t) { return t.name == k.name; });
    if (range_m <= params_.outer_range_m) {
      active_.push_back({static_cast<float>(rel_x), static_cast<float>(rel_y),
                         static_cast<float>(vx), static_cast<float>(vy)});
      closest_range_m_ = std::min(closest_range_m_, range_m);
      if (it == tracked_.end()) {
        tracked_.push_back({k.name, true});
        continue;
      }
    }
    if (it != tracked_.end()) it->seen = true;
  }
  std::erase_if(tracked_, [](const Tracked& t) { return !t.seen; });

  if (active_.empty()) return {};
  const double outer = params_.outer_range_m;
  const double inner = params_.inner_range_m;
  const double fraction = outer > inner
                              ? std::clamp((outer - closest_range_m_) / (outer - inner), 0.0, 1.0)
                              : (closest_range_m_ <= inner ? 1.0 : 0.0);
  const double weight = params_.priority * fraction;
  if (!(weight > 0.0)) return {};

  fill_utility(grid, ctx.nav.heading_deg);
  helm::BehaviourOutput out;
  out.has_objective = true;
  out.priority_weight = weight;
  return out;
}

void BhvCollisionAvoidance::fill_utility(helm::UtilityGrid& grid, double heading_deg) const {
  // Single precision in the cell loop: metre-scale ranges need no more, and it doubles the
  // SIMD width. The loop over courses has no branch so that it vectorises.
  const CourseUnits& units = course_units();
  // The turn to each course, the same for every speed: its duration, and for each of
  // kTurnLegs equal parts of the arc, the part's chord direction scaled by chord / arc
  // (ownship's mean velocity over that part, per m/s). Six chords of at most 30 degrees stay
  // within 3.5 % of the turn radius of the arc.
  constexpr int kTurnLegs = 6;
  std::array<float, kCourseCount> leg_s{};
  std::array<std::array<float, kCourseCount>, kTurnLegs> leg_east{};
  std::array<std::array<float, kCourseCount>, kTurnLegs> leg_north{};
  const bool turns = params_.turn_rate_degps > 0.0 && std::isfinite(heading_deg);
  for (std::size_t c = 0; turns && c < kCourseCount; ++c) {
    const double delta_deg = wrap_deg_180(helm::course_of(static_cast<int>(c)) - heading_deg);
    const double part_rad = deg_to_rad(delta_deg / kTurnLegs);
    const double half = std::abs(part_rad) / 2.0;
    const double chord_per_arc = half > 1e-9 ? std::sin(half) / half : 1.0;
    leg_s[c] = static_cast<float>(std::abs(delta_deg) / kTurnLegs / params_.turn_rate_degps);
    // Each chord points half a part further round than the end of the previous one: rotate
    // the first chord's direction by one part per leg.
    const double first_rad = deg_to_rad(heading_deg) + part_rad / 2.0;
    double e = std::sin(first_rad);
    double n = std::cos(first_rad);
    const double step_sin = std::sin(part_rad);
    const double step_cos = std::cos(part_rad);
    for (int j = 0; j < kTurnLegs; ++j) {
      leg_east[j][c] = static_cast<float>(chord_per_arc * e);
      leg_north[j][c] = static_cast<float>(chord_per_arc * n);
      const double next_e = e * step_cos + n * step_sin;  // compass angle grows clockwise
      n = n * step_cos - e * step_sin;
      e = next_e;
    }
  }
  // Squared minimum of |p + v t| over local time [lo, hi] (hi >= lo).
  auto leg_min = [](float px, float py, float vx, float vy, float lo, float hi) {
    const float vv = std::max(vx * vx + vy * vy, 1e-12f);
    const float t = std::clamp(-(px * vx + py * vy) / vv, lo, hi);
    const float dx = px + vx * t;
    const float dy = py + vy * t;
    return dx * dx + dy * dy;
  };
  // Added to the distance of an empty leg (arithmetic rather than a branch, which vectorises).
  constexpr float kEmpty = 1e30f;
  const float lo_m = static_cast<float>(params_.min_util_cpa_m);
  const float hi_m = static_cast<float>(params_.max_util_cpa_m);
  const float lo_sq = lo_m * lo_m;
  const float hi_sq = hi_m * hi_m;
  const float per_m = 100.0f / (hi_m - lo_m);
  const float horizon_s = static_cast<float>(usable_horizon(params_.horizon_s));
  const float from_s = std::min(static_cast<float>(params_.committed_time_s), horizon_s);

  std::array<float, kCourseCount> cpa_sq;
  std::array<float, kCourseCount> from_buf;  // per course: where the CPA search starts
  std::array<float, kCourseCount> px_buf;    // relative position at the current leg's start
  std::array<float, kCourseCount> py_buf;
  float* cells = grid.data();
  for (int s = 0; s < kSpeedCount; ++s) {
    const float speed = static_cast<float>(helm::speed_of(s));
    // u(cpa) is non-decreasing, so the minimum utility over contacts is u of the minimum CPA.
    cpa_sq.fill(std::numeric_limits<float>::infinity());
    for (const Active& a : active_) {
      if (!turns) {
        for (std::size_t c = 0; c < cpa_sq.size(); ++c) {
          const float vx = a.vx_mps - speed * units.east[c];
          const float vy = a.vy_mps - speed * units.north[c];
          // Closing: the true CPA. Already opening: the CPA from committed_time_s ahead,
          // which tells an opening course from a merely parallel one.
          const float from = a.rel_x_m * vx + a.rel_y_m * vy < 0.0f ? 0.0f : from_s;
          cpa_sq[c] = std::min(cpa_sq[c], leg_min(a.rel_x_m, a.rel_y_m, vx, vy, from, horizon_s));
        }
        continue;
      }
      // Relative motion in legs: the turn's chords, then straight on the cell's course to the
      // horizon; the course ahead has legs of no duration. Legs outer, courses inner, so that
      // the course loops vectorise.
      for (std::size_t c = 0; c < kCourseCount; ++c) {
        const float ux = a.vx_mps - speed * leg_east[0][c];
        const float uy = a.vy_mps - speed * leg_north[0][c];
        // Closing at first (along the first chord, which is the course itself when no turn is
        // needed): the true CPA; already opening: from committed_time_s on.
        from_buf[c] = a.rel_x_m * ux + a.rel_y_m * uy < 0.0f ? 0.0f : from_s;
        px_buf[c] = a.rel_x_m;
        py_buf[c] = a.rel_y_m;
      }
      for (int j = 0; j < kTurnLegs; ++j) {
        const float t0_scale = static_cast<float>(j);
        for (std::size_t c = 0; c < kCourseCount; ++c) {
          const float dur = leg_s[c];
          const float t0 = t0_scale * dur;
          const float ux = a.vx_mps - speed * leg_east[j][c];
          const float uy = a.vy_mps - speed * leg_north[j][c];
          const float lo = std::max(from_buf[c] - t0, 0.0f);
          const float hi = std::min(dur, horizon_s - t0);
          const float d = leg_min(px_buf[c], py_buf[c], ux, uy, lo, std::max(hi, lo));
          cpa_sq[c] = std::min(cpa_sq[c], d + kEmpty * static_cast<float>(lo >= hi));
          px_buf[c] += ux * dur;
          py_buf[c] += uy * dur;
        }
      }
      for (std::size_t c = 0; c < kCourseCount; ++c) {
        const float t0 = static_cast<float>(kTurnLegs) * leg_s[c];
        const float vx = a.vx_mps - speed * units.east[c];
        const float vy = a.vy_mps - speed * units.north[c];
        const float lo = std::max(from_buf[c] - t0, 0.0f);
        const float hi = horizon_s - t0;
        const float d = leg_min(px_buf[c], py_buf[c], vx, vy, lo, std::max(hi, lo));
        cpa_sq[c] = std::min(cpa_sq[c], d + kEmpty * static_cast<float>(lo > hi));
      }
    }
    float* row = cells + s * kCourseCount;
    for (std::size_t c = 0; c < cpa_sq.size(); ++c) {
      const float d_sq = cpa_sq[c];
      // Compare squares first: the square root is only needed on the ramp.
      if (d_sq >= hi_sq) {
        row[c] = 100.0f;
      } else if (d_sq <= lo_sq) {
        row[c] = 0.0f;
      } else {
        row[c] = per_m * (std::sqrt(d_sq) - lo_m);
      }
    }
  }
}

}  // namespace convoy::behaviours
