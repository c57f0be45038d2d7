#pragma once
// Collision avoidance guardrail (MOOS BHV_AvoidCollision-like, convoy-facts section 8): for
// each (course, speed) cell of the decision domain, the closest point of approach (CPA) to
// each nearby contact, both moving in straight lines, is mapped to a utility; the priority
// weight grows as the closest contact gets nearer.

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include "convoy/behaviours/params.h"
#include "convoy/helm/behaviour.h"

namespace convoy::behaviours {

/// A straight-line track: position and a constant velocity given as compass course and speed
/// (velocity = (speed * sin course, speed * cos course), x east, y north).
struct Track {
  double x_m = 0.0;
  double y_m = 0.0;
  double course_deg = 0.0;
  double speed_mps = 0.0;
};

/// CPA distance for a contact at relative position (rel_x_m, rel_y_m) = contact - own with
/// relative velocity (rel_vx_mps, rel_vy_mps) = v_contact - v_own: the minimum of
/// |p + v t| over t in [0, horizon_s]. A horizon <= 0 gives the current range.
double relative_cpa_distance_m(double rel_x_m, double rel_y_m, double rel_vx_mps, double rel_vy_mps,
                               double horizon_s);

/// CPA distance between two straight-line tracks over t in [0, horizon_s].
double cpa_distance_m(const Track& own, const Track& contact, double horizon_s);

/// The guardrail. Each tick it reads ctx.contacts and ctx.nav:
/// - a contact is skipped when any field is non-finite, its speed is negative, or its report
///   is older than contact_timeout_s (ctx.time_s - stamp_s > timeout); a fresh report is
///   dead-reckoned along its course from stamp_s to ctx.time_s (never backwards);
/// - a contact within outer_range_m is active and starts being tracked; a tracked contact is
///   forgotten once beyond completed_range_m (or skipped, or absent); between outer and
///   completed it stays tracked but contributes nothing (its weight would be 0);
/// - utility of a cell = min over active contacts of u(cpa), u = 0 at cpa <= min_util_cpa_m,
///   100 at cpa >= max_util_cpa_m, linear between; CPA over [0, horizon_s] with ownship
///   leaving its current position at the cell's speed and course (reached at once, or with
///   turn_rate_degps > 0 after turning the short way from ctx.nav.heading_deg at that rate);
/// - weight = priority * clamp((outer - r) / (outer - inner), 0, 1), r the range of the
///   closest active contact (full weight at or inside inner_range_m);
/// - has_objective only when the weight is > 0. Non-finite own position: no objective.
/// The cell loop runs in single precision (utility within 1e-3 of the double-precision
/// closed form) and allocates nothing once the buffers have grown to the contacts seen.
class BhvCollisionAvoidance : public helm::Behaviour {
 public:
  /// Throws convoy::ConfigError when params.validate() fails.
  BhvCollisionAvoidance(std::string name, CollisionAvoidanceParams params);

  helm::BehaviourOutput tick(const helm::HelmContext& ctx, helm::UtilityGrid& grid) override;
  /// Both life-cycle hooks forget every tracked contact.
  void on_run_start() override;
  void on_idle() override;

  const CollisionAvoidanceParams& params() const { return params_; }

  /// Contacts this behaviour leaves alone: a follower's convoy target, whose spacing the convoy
  /// behaviour already controls (full stop at 3 m along the trail or in a straight line).
  /// Avoiding it too would fight the convoy law on every tick at the 7 m spacing.
  void set_ignored(std::vector<std::string> names) { ignored_ = std::move(names); }
  /// Active contacts on the last tick.
  std::size_t active_count() const { return active_.size(); }
  /// Range of the closest active contact on the last tick; +inf when there was none.
  double closest_range_m() const { return closest_range_m_; }
  /// Contacts currently tracked (entered outer range and not yet forgotten).
  std::size_t tracked_count() const { return tracked_.size(); }
  bool tracking(std::string_view contact_name) const;

 private:
  std::vector<std::string> ignored_;
  struct Active {
    float rel_x_m;  ///< contact - own, now
    float rel_y_m;
    float vx_mps;  ///< contact velocity
    float vy_mps;
  };
  struct Tracked {
    std::string name;
    bool seen;  ///< refreshed this tick
  };

  void fill_utility(helm::UtilityGrid& grid, double heading_deg) const;

  CollisionAvoidanceParams params_;
  std::vector<Active> active_;
  std::vector<Tracked> tracked_;
  double closest_range_m_;
};

}  // namespace convoy::behaviours
