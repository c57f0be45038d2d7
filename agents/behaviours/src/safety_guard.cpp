#include "convoy/behaviours/safety_guard.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>
#include <vector>

#include "convoy/common/angles.h"
#include "convoy/common/validation.h"

namespace convoy::behaviours {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
// Slack on "no closer than now": the prediction of a parallel contact wobbles by rounding.
constexpr double kNoCloserSlackM = 0.01;

// A contact now (dead-reckoned to the guard's time), where it will be at each prediction step
// (track[0] is now), and whether it is an unseen stop.
struct Moving {
  double x_m, y_m, range_m;
  bool unseen;
  double scale;  ///< its clear and escape distances are the guard's times this (<= 1)
  std::vector<std::pair<double, double>> track;
};

// Runs a contact on for dt_s from (x, y, heading) at speed, turning at rate_degps that dies away
// with time constant tau_s (tau_s <= 0: straight on).
void run_on(double& x, double& y, double& heading_deg, double& rate_degps, double speed_mps,
            double tau_s, double dt_s) {
  double turn_deg = 0.0;
  if (tau_s > 0.0 && rate_degps != 0.0) {
    const double decay = std::exp(-dt_s / tau_s);
    turn_deg = rate_degps * tau_s * (1.0 - decay);
    rate_degps *= decay;
  }
  const double mid_rad = deg_to_rad(heading_deg + turn_deg / 2.0);
  x += speed_mps * dt_s * std::sin(mid_rad);
  y += speed_mps * dt_s * std::cos(mid_rad);
  heading_deg += turn_deg;
}

// The turn-away check samples half a circle this finely.
constexpr int kTurnSamples = 12;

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
        floor_(near_.size()),
        steps_(std::max(1, static_cast<int>(std::ceil(p.horizon_s / p.step_s)))),
        decay_(std::exp(-p.step_s / p.speed_time_constant_s)),
        yaw_decay_(std::exp(-p.step_s / p.turn_time_constant_s)),
        pivot_decay_(std::exp(-p.step_s / p.pivot_time_constant_s)),
        creep_radius_m_(p.min_turn_radius_m + p.turn_radius_per_speed_s * p.creep_speed_mps) {
    for (const Moving& c : near_) any_unseen_ = any_unseen_ || c.unseen;
  }

  /// Closest predicted approach to any contact for (course, speed); `clear` as in the header.
  /// With `pivot`, the hull first turns on the spot to within pivot_done_deg of the course.
  double closest(double course_deg, double speed_mps, bool& clear, bool pivot = false) {
    std::fill(min_d_.begin(), min_d_.end(), kInf);
    double x = nav_.x_m, y = nav_.y_m, heading = nav_.heading_deg;
    double u = std::max(nav_.speed_mps, 0.0);
    double rate =
        std::isfinite(nav_.yaw_rate_degps)
            ? std::clamp(nav_.yaw_rate_degps, -p_.max_turn_rate_degps, p_.max_turn_rate_degps)
            : 0.0;
    int i = 1;
    if (pivot) {
      const double side = wrap_deg_180(course_deg - heading) > 0.0 ? 1.0 : -1.0;
      double pivot_rate = 0.0;
      for (; i <= steps_ && std::abs(wrap_deg_180(course_deg - heading)) > p_.pivot_done_deg; ++i) {
        pivot_rate =
            side * p_.pivot_rate_degps + (pivot_rate - side * p_.pivot_rate_degps) * pivot_decay_;
        heading += pivot_rate * p_.step_s;
      }
      u = 0.0;
      rate = 0.0;
      for (std::size_t k = 0; k < near_.size(); ++k) {  // where it stays meanwhile
        const Moving& c = near_[k];
        for (int j = 0; j < i; ++j) {
          const double dx = c.track[j].first - x;
          const double dy = c.track[j].second - y;
          min_d_[k] = std::min(min_d_[k], dx * dx + dy * dy);
        }
      }
    }
    for (; i <= steps_; ++i) {
      // Slowing down, the thrust (and with it the rudder) is the one for the lower speed: a
      // hull coasting down from 1.4 m/s to a creep turns hardly more than the creep would.
      const double v = std::min(u, speed_mps);
      const double max_turn_deg =
          std::min(rad_to_deg(v / (p_.min_turn_radius_m + p_.turn_radius_per_speed_s * v)),
                   p_.max_turn_rate_degps) *
          p_.step_s;
      // The turn rate builds up towards the one wanted (and dies away from the present one).
      const double error_deg = wrap_deg_180(course_deg - heading);
      const double wanted_rate = std::clamp(error_deg, -max_turn_deg, max_turn_deg) / p_.step_s;
      rate = wanted_rate + (rate - wanted_rate) * yaw_decay_;
      double turn = rate * p_.step_s;
      if (error_deg * turn > 0.0 && std::abs(turn) > std::abs(error_deg)) turn = error_deg;
      const double mid_rad = deg_to_rad(heading + turn / 2.0);
      const double u_next = speed_mps + (u - speed_mps) * decay_;
      const double ds = 0.5 * (u + u_next) * p_.step_s;
      x += ds * std::sin(mid_rad);
      y += ds * std::cos(mid_rad);
      heading += turn;
      u = u_next;
      for (std::size_t k = 0; k < near_.size(); ++k) {  // squared here, rooted below
        const Moving& c = near_[k];
        const double dx = c.track[i].first - x;
        const double dy = c.track[i].second - y;
        min_d_[k] = std::min(min_d_[k], dx * dx + dy * dy);
      }
    }
    for (double& d : min_d_) d = std::sqrt(d);
    clear = true;
    heard_in_way_ = false;
    double closest = kInf;
    for (std::size_t k = 0; k < near_.size(); ++k) {
      const Moving& c = near_[k];
      closest = std::min(closest, min_d_[k]);
      const double scale = c.scale;
      const double clear_m = scale * p_.clear_distance_m;
      const double escape_m = scale * p_.escape_distance_m;
      const double escape_range_m = scale * p_.escape_range_m;
      floor_[k] = std::min(clear_m, c.range_m - kNoCloserSlackM);
      if (min_d_[k] >= floor_[k]) continue;
      // The escape's floor rises from escape_distance_m inside the clear distance to the clear
      // distance itself at escape_range_m, so that a step in range never flips the verdict.
      const double band_m = escape_range_m - clear_m;
      const double rise = band_m > 0.0 ? std::clamp((c.range_m - clear_m) / band_m, 0.0, 1.0) : 0.0;
      floor_[k] = escape_m + rise * (clear_m - escape_m);
      bool escapes = c.range_m < escape_range_m && min_d_[k] >= floor_[k];
      if (escapes && !c.unseen) {  // unseen ones: the turn-away check below instead
        const double end_d = std::hypot(c.track[steps_].first - x, c.track[steps_].second - y);
        escapes = end_d > c.range_m;
      }
      if (!escapes) {
        clear = false;
        if (!c.unseen) heard_in_way_ = true;
      }
    }
    if (clear && any_unseen_ && !turns_away(x, y, heading)) clear = false;
    return closest;
  }

  /// Whether a hull heard (not only an unseen stop) made the last candidate not clear.
  bool heard_in_way() const { return heard_in_way_; }

 private:
  /// From (x, y, heading) a tightest creep turn one way or the other goes half round keeping
  /// every unseen contact at least its floor_ off (unseen contacts do not move).
  bool turns_away(double x, double y, double heading_deg) const {
    const double r = creep_radius_m_;
    for (const int side : {1, -1}) {
      // Centre of the turn: r to starboard (side 1) or to port, off the bow.
      const double to_centre = deg_to_rad(heading_deg + side * 90.0);
      const double cx = x + r * std::sin(to_centre);
      const double cy = y + r * std::cos(to_centre);
      bool ok = true;
      for (int i = 1; i <= kTurnSamples && ok; ++i) {
        // Around the centre from the start point, the way the bow swings.
        const double a = to_centre + kPi + side * kPi * i / kTurnSamples;
        const double px = cx + r * std::sin(a);
        const double py = cy + r * std::cos(a);
        for (std::size_t k = 0; k < near_.size(); ++k) {
          const Moving& c = near_[k];
          if (c.unseen && std::hypot(c.x_m - px, c.y_m - py) < floor_[k]) {
            ok = false;
            break;
          }
        }
      }
      if (ok) return true;
    }
    return false;
  }

  const SafetyGuardParams& p_;
  const helm::OwnNav& nav_;
  std::vector<Moving> near_;
  std::vector<double> min_d_;
  std::vector<double> floor_;  ///< the separation each contact's rule asked for, last candidate
  int steps_;
  double decay_;
  double yaw_decay_;
  double pivot_decay_;
  double creep_radius_m_;
  bool any_unseen_ = false;
  bool heard_in_way_ = false;
};

}  // namespace

double contact_turn_rate_degps(const SafetyGuardParams& params, const helm::Contact& previous,
                               double heading_deg, double stamp_s) {
  if (previous.name.empty() || previous.unseen) return 0.0;
  const double dt_s = stamp_s - previous.stamp_s;
  if (!(dt_s > 0.0) || !(dt_s <= params.contact_turn_max_gap_s)) return 0.0;
  const double rate = wrap_deg_180(heading_deg - previous.heading_deg) / dt_s;
  if (!std::isfinite(rate)) return 0.0;
  return std::clamp(rate, -params.max_contact_turn_rate_degps, params.max_contact_turn_rate_degps);
}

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
  const double creep_radius_m =
      params.min_turn_radius_m + params.turn_radius_per_speed_s * params.creep_speed_mps;
  const int steps = std::max(1, static_cast<int>(std::ceil(params.horizon_s / params.step_s)));
  std::vector<Moving> near;
  for (const helm::Contact& c : contacts) {
    if (!finite_contact(c)) continue;
    const double age_s = now_s - c.stamp_s;
    if (!(age_s <= params.contact_timeout_s)) continue;
    const double speed = c.unseen ? 0.0 : c.speed_mps;
    const double tau_s = params.contact_turn_time_constant_s;
    double rate = c.unseen || !std::isfinite(c.turn_rate_degps)
                      ? 0.0
                      : std::clamp(c.turn_rate_degps, -params.max_contact_turn_rate_degps,
                                   params.max_contact_turn_rate_degps);
    double x = c.x_m, y = c.y_m, heading = c.heading_deg;
    // Dead-reckoned to now (never backwards) in steps no longer than the prediction's.
    const double dt = std::max(age_s, 0.0);
    const int catch_up = static_cast<int>(std::ceil(dt / params.step_s));
    for (int j = 0; j < catch_up; ++j) run_on(x, y, heading, rate, speed, tau_s, dt / catch_up);
    const double range = std::hypot(x - nav.x_m, y - nav.y_m);
    // Out of reach within the horizon whatever either does (and of a turn after it).
    const double reach_m = params.clear_distance_m + (c.unseen ? 2.0 * creep_radius_m : 0.0);
    if (range > reach_m + (top_speed + speed) * params.horizon_s) continue;
    double scale = 1.0;
    if (c.unseen) scale = std::min(scale, params.unseen_clear_distance_m / params.clear_distance_m);
    // Abaft the beam: one coming up from behind; one ahead is kept clear of as any other.
    const double bearing_deg = rad_to_deg(std::atan2(x - nav.x_m, y - nav.y_m));
    if (c.gives_way && std::abs(wrap_deg_180(bearing_deg - nav.heading_deg)) > 90.0) {
      scale = std::min(scale, params.stand_on_clear_distance_m / params.clear_distance_m);
    }
    Moving m{x, y, range, c.unseen, scale, {}};
    m.track.reserve(static_cast<std::size_t>(steps) + 1);
    m.track.emplace_back(x, y);
    for (int j = 1; j <= steps; ++j) {
      run_on(x, y, heading, rate, speed, tau_s, params.step_s);
      m.track.emplace_back(x, y);
    }
    near.push_back(std::move(m));
  }
  if (near.empty()) return out;
  Predictor predictor(params, nav, std::move(near));

  bool clear = false;
  out.predicted_min_separation_m = predictor.closest(course_deg, wanted, clear);
  if (clear) return out;
  const bool heard = predictor.heard_in_way();
  const auto result = [heard](GuardResult g) {
    g.heard_in_way = heard;
    return g;
  };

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
    return result({course_deg, clear_speed, clear_speed < speed_mps, false, clear_separation});
  }

  // Only a creep or a stop is clear there: the nearest course that is clear at a useful speed
  // (the helm's, halved down to twice the creep, then by speed steps down to the creep; the
  // creep itself when the helm wants less, as a stop that is not clear leaves the hull, which
  // turns only under way, to coast on into a box).
  double best_course = course_deg;
  const int half_turns = static_cast<int>(std::floor(180.0 / params.course_step_deg));
  for (int j = 1; j <= half_turns; ++j) {
    for (const int side : {1, -1}) {
      const double c = wrap_deg_360(course_deg + side * j * params.course_step_deg);
      for (double v = std::max(wanted, params.creep_speed_mps); v >= params.creep_speed_mps;
           v = v > 2.0 * params.creep_speed_mps ? v / 2.0 : v - params.speed_step_mps) {
        const double separation = predictor.closest(c, v, clear);
        if (clear) return result({c, v, v < speed_mps, true, separation});
        if (separation > best_separation) {
          best_separation = separation;
          best_course = c;
          best_speed = v;
        }
      }
    }
  }
  // Boxed in at a standstill (only a stop is clear, if that): turn on the spot to the nearest
  // course that is clear at a creep.
  if (params.pivot && clear_speed <= 0.0 &&
      std::max(nav.speed_mps, 0.0) <= params.pivot_max_speed_mps) {
    for (int j = 0; j <= half_turns; ++j) {
      for (const int side : {1, -1}) {
        if (j == 0 && side < 0) continue;
        const double c = wrap_deg_360(course_deg + side * j * params.course_step_deg);
        const double separation = predictor.closest(c, params.creep_speed_mps, clear, true);
        if (clear) {
          GuardResult g{c, params.creep_speed_mps, params.creep_speed_mps < speed_mps, j != 0,
                        separation};
          g.pivot = true;
          return result(g);
        }
      }
    }
  }
  if (clear_speed >= 0.0) {
    return result({course_deg, clear_speed, clear_speed < speed_mps, false, clear_separation});
  }
  return result({best_course, best_speed, best_speed < speed_mps, best_course != course_deg,
                 best_separation});
}

}  // namespace convoy::behaviours
