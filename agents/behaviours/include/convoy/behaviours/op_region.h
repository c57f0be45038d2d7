#pragma once
// Operating-region guardrail (MOOS BHV_OpRegion-like, convoy-facts section 8): a convex
// polygon the vehicle must stay in. Leaving it either makes the helm stop the vehicle
// (all-stop, with the reason) or, in the recovering variant, produces an objective that steers
// back in.

#include <optional>
#include <string>
#include <vector>

#include "convoy/behaviours/params.h"
#include "convoy/helm/behaviour.h"

namespace convoy::behaviours {

/// True when (x_m, y_m) is inside or on the boundary (within 1e-9 m) of the convex polygon,
/// whose vertices may wind either way. Fewer than 3 vertices, or a non-finite point: false.
bool point_in_convex_polygon(const std::vector<Point2>& polygon, double x_m, double y_m);

/// The point of the polygon's boundary (its closed chain of edges) nearest to (x_m, y_m).
/// Requires a non-empty polygon; one vertex gives that vertex.
Point2 closest_point_on_boundary(const std::vector<Point2>& polygon, double x_m, double y_m);

/// The guardrail. An empty polygon means no region: the behaviour never speaks.
/// With arm_on_entry (the default) nothing is enforced until the first tick the vehicle is
/// inside the region; without it the region is enforced from the first tick.
/// - kAllStop: the first tick with ownship outside (a non-finite position counts as outside)
///   latches the all-stop; from then on every tick returns all_stop_reason
///   "outside operating region at (x, y)" (the position where it was found outside, 1 decimal)
///   and no objective, even if the vehicle drifts back in, until reset() (MOOS semantics: the
///   latch also survives the life-cycle hooks). Inside and not latched: nothing.
/// - kRecover: outside, an objective with weight = priority: a course peak at the bearing to
///   the closest point of the boundary (the shortest way back in; this keeps the excursion
///   small, where steering at the centroid would cross deep into the region), flat within
///   recover_course_tolerance_deg of it, coupled 2:1 with a speed peak at kRecoverSpeedMps.
///   Inside, or a non-finite position: nothing.
class BhvOpRegion : public helm::Behaviour {
 public:
  /// Speed of the recover objective: moderate, well inside the domain's 2 m/s.
  static constexpr double kRecoverSpeedMps = 1.0;

  /// Throws convoy::ConfigError when params.validate() fails or the polygon is not convex
  /// (or all its vertices are collinear).
  BhvOpRegion(std::string name, OpRegionParams params);

  helm::BehaviourOutput tick(const helm::HelmContext& ctx, helm::UtilityGrid& grid) override;

  /// True inside or on the boundary; always true when no region is set.
  bool contains(double x_m, double y_m) const;
  /// All-stop latched (kAllStop mode only).
  bool latched() const { return latched_reason_.has_value(); }
  /// Clears the all-stop latch; the next tick re-evaluates the position.
  void reset() { latched_reason_.reset(); }

  const OpRegionParams& params() const { return params_; }

 private:
  OpRegionParams params_;
  std::optional<std::string> latched_reason_;
  bool armed_ = false;  ///< with arm_on_entry: set on the first tick inside the region
};

}  // namespace convoy::behaviours
