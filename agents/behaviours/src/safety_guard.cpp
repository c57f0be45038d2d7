#include "convoy/behaviours/safety_guard.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "convoy/common/angles.h"
#include "convoy/common/validation.h"

namespace convoy::behaviours {

void SafetyGuardParams::validate(const std::string& p) const {
  require_positive(p + ".clear_distance_m", clear_distance_m);
  require_positive(p + ".escape_distance_m", escape_distance_m);
  if (escape_distance_m > clear_distance_m) {
    fail_config(p + ".escape_distance_m", escape_distance_m, "must be <= clear_distance_m");
  }
  if (escape_range_m < clear_distance_m) {
    fail_config(p + ".escape_range_m", escape_range_m, "must be >= clear_distance_m");
  }
  require_positive(p + ".horizon_s", horizon_s);
  require_positive(p + ".step_s", step_s);
  if (step_s > horizon_s) fail_config(p + ".step_s", step_s, "must be <= horizon_s");
  require_positive(p + ".speed_time_constant_s", speed_time_constant_s);
  require_positive(p + ".min_turn_radius_m", min_turn_radius_m);
  require_non_negative(p + ".turn_radius_per_speed_s", turn_radius_per_speed_s);
  require_in_range(p + ".max_turn_rate_degps", max_turn_rate_degps, 1e-3, 360.0);
  require_positive(p + ".speed_step_mps", speed_step_mps);
  require_non_negative(p + ".creep_speed_mps", creep_speed_mps);
  require_in_range(p + ".course_step_deg", course_step_deg, 0.1, 90.0);
  require_positive(p + ".contact_timeout_s", contact_timeout_s);
}

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
// Slack on "no closer than now": the prediction of a parallel contact wobbles by rounding.
constexpr double kNoCloserSlackM = 0.01;

// A contact now (dead-reckoned to the guard's time) and its velocity.
struct Moving {
  double x_m, y_m, vx_mps, vy_mps, range_m;
};

bool finite_contact(const helm::Contact& c) {
  return std::isfinite(c.x_m) && std::isfinite(c.y_m) && std::isfinite(c.heading_deg) &&
         std::isfinite(c.speed_mps) && std::isfinite(c.stamp_s) && c.speed_mps >= 0.0;
}

class Predictor {
 public:
  Predictor(const SafetyGuardParams& p, const helm::OwnNav& nav, std::vector<Moving> near)
      : p_(p),
        nav_(nav),
        near_(std::move(near)),
        min_d_(near_.size()),
        steps_(std::max(1, static_cast<int>(std::ceil(p.horizon_s / p.step_s)))),
        decay_(std::exp(-p.step_s / p.speed_time_constant_s)) {}

  /// Closest predicted approach to any contact for (course, speed); `clear` as in the header.
  double closest(double course_deg, double speed_mps, bool& clear) {
    std::fill(min_d_.begin(), min_d_.end(), kInf);
    const double end_t = steps_ * p_.step_s;
    double x = nav_.x_m, y = nav_.y_m, heading = nav_.heading_deg;
    double u = std::max(nav_.speed_mps, 0.0);
    for (int i = 1; i <= steps_; ++i) {
      const double max_turn_deg =
          std::min(rad_to_deg(u / (p_.min_turn_radius_m + p_.turn_radius_per_speed_s * u)),
                   p_.max_turn_rate_degps) *
          p_.step_s;
      const double turn =
          std::clamp(wrap_deg_180(course_deg - heading), -max_turn_deg, max_turn_deg);
      const double mid_rad = deg_to_rad(heading + turn / 2.0);
      const double u_next = speed_mps + (u - speed_mps) * decay_;
      const double ds = 0.5 * (u + u_next) * p_.step_s;
      x += ds * std::sin(mid_rad);
      y += ds * std::cos(mid_rad);
      heading += turn;
      u = u_next;
      const double t = i * p_.step_s;
      for (std::size_t k = 0; k < near_.size(); ++k) {  // squared here, rooted below
        const Moving& c = near_[k];
        const double dx = c.x_m + c.vx_mps * t - x;
        const double dy = c.y_m + c.vy_mps * t - y;
        min_d_[k] = std::min(min_d_[k], dx * dx + dy * dy);
      }
    }
    for (double& d : min_d_) d = std::sqrt(d);
    clear = true;
    double closest = kInf;
    for (std::size_t k = 0; k < near_.size(); ++k) {
      const Moving& c = near_[k];
      closest = std::min(closest, min_d_[k]);
      if (min_d_[k] >= std::min(p_.clear_distance_m, c.range_m - kNoCloserSlackM)) continue;
      const double end_d = std::hypot(c.x_m + c.vx_mps * end_t - x, c.y_m + c.vy_mps * end_t - y);
      // The escape's floor rises from escape_distance_m inside the clear distance to the clear
      // distance itself at escape_range_m, so that a step in range never flips the verdict.
      const double band_m = p_.escape_range_m - p_.clear_distance_m;
      const double rise =
          band_m > 0.0 ? std::clamp((c.range_m - p_.clear_distance_m) / band_m, 0.0, 1.0) : 0.0;
      const double floor_m =
          p_.escape_distance_m + rise * (p_.clear_distance_m - p_.escape_distance_m);
      const bool escapes =
          c.range_m < p_.escape_range_m && min_d_[k] >= floor_m && end_d > c.range_m;
      if (!escapes) clear = false;
    }
    return closest;
  }

 private:
  const SafetyGuardParams& p_;
  const helm::OwnNav& nav_;
  std::vector<Moving> near_;
  std::vector<double> min_d_;
  int steps_;
  double decay_;
};

}  // namespace

GuardResult guard_motion(const SafetyGuardParams& params, double now_s, const helm::OwnNav& nav,
                         double course_deg, double speed_mps,
                         const std::vector<helm::Contact>& contacts) {
  GuardResult out{course_deg, speed_mps, false, false, kInf};
  if (!params.enabled || !std::isfinite(nav.x_m) || !std::isfinite(nav.y_m) ||
      !std::isfinite(nav.heading_deg) || !std::isfinite(nav.speed_mps) ||
      !std::isfinite(course_deg) || !std::isfinite(speed_mps) || !std::isfinite(now_s)) {
    return out;
  }
  const double wanted = std::max(speed_mps, 0.0);
  const double top_speed = std::max(std::max(nav.speed_mps, 0.0), wanted);
  std::vector<Moving> near;
  for (const helm::Contact& c : contacts) {
    if (!finite_contact(c)) continue;
    const double age_s = now_s - c.stamp_s;
    if (!(age_s <= params.contact_timeout_s)) continue;
    const double rad = deg_to_rad(c.heading_deg);
    const double vx = c.speed_mps * std::sin(rad);
    const double vy = c.speed_mps * std::cos(rad);
    const double dt = std::max(age_s, 0.0);
    const double x = c.x_m + vx * dt;
    const double y = c.y_m + vy * dt;
    const double range = std::hypot(x - nav.x_m, y - nav.y_m);
    // Out of reach within the horizon whatever either does.
    if (range > params.clear_distance_m + (top_speed + c.speed_mps) * params.horizon_s) continue;
    near.push_back({x, y, vx, vy, range});
  }
  if (near.empty()) return out;
  Predictor predictor(params, nav, std::move(near));

  bool clear = false;
  out.predicted_min_separation_m = predictor.closest(course_deg, wanted, clear);
  if (clear) return out;

  // Slow down on the helm's course.
  double best_speed = wanted;
  double best_separation = out.predicted_min_separation_m;
  double clear_speed = -1.0;
  double clear_separation = kInf;
  for (int n = 1;; ++n) {
    double candidate = wanted - n * params.speed_step_mps;
    if (candidate < 1e-9) candidate = 0.0;  // no rounding residue for "stop"
    const double separation = predictor.closest(course_deg, candidate, clear);
    if (clear) {
      clear_speed = candidate;
      clear_separation = separation;
      break;
    }
    if (separation >= best_separation) {
      best_separation = separation;
      best_speed = candidate;
    }
    if (candidate <= 0.0) break;
  }
  if (clear_speed > params.creep_speed_mps || (clear_speed >= 0.0 && clear_speed >= wanted)) {
    return {course_deg, clear_speed, clear_speed < speed_mps, false, clear_separation};
  }

  // Only a creep or a stop is clear there: the nearest course that is clear at a useful speed
  // (the helm's, halved down to twice the creep, then by speed steps down to the creep).
  double best_course = course_deg;
  const int half_turns = static_cast<int>(std::floor(180.0 / params.course_step_deg));
  for (int j = 1; j <= half_turns; ++j) {
    for (const int side : {1, -1}) {
      const double c = wrap_deg_360(course_deg + side * j * params.course_step_deg);
      for (double v = wanted; v >= params.creep_speed_mps;
           v = v > 2.0 * params.creep_speed_mps ? v / 2.0 : v - params.speed_step_mps) {
        const double separation = predictor.closest(c, v, clear);
        if (clear) return {c, v, v < speed_mps, true, separation};
        if (separation > best_separation) {
          best_separation = separation;
          best_course = c;
          best_speed = v;
        }
      }
    }
  }
  if (clear_speed >= 0.0) {
    return {course_deg, clear_speed, clear_speed < speed_mps, false, clear_separation};
  }
  return {best_course, best_speed, best_speed < speed_mps, best_course != course_deg,
          best_separation};
}

}  // namespace convoy::behaviours
