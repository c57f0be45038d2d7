#pragma once
// Waypoint behaviour: drives a polyline (optionally several laps of a closed circuit) by
// track-line following. The first leg runs from where the vehicle is when the behaviour starts
// (the lead-in) to the first point. On each leg the course points at a spot lead_distance_m
// ahead of the vehicle's projection on the track line, which keeps the path straight between
// waypoints. A waypoint is reached inside capture_radius_m, or inside slip_radius_m once the
// range to it starts growing or the vehicle is past the perpendicular through it. After the last
// point of the last lap the behaviour completes.

#include <cstddef>
#include <vector>

#include "convoy/behaviours/params.h"
#include "convoy/helm/behaviour.h"

namespace convoy::behaviours {

/// The leg to resume `route` (laps unrolled) at from `at`: the index of the waypoint that ends
/// the leg nearest to it. The laps, which repeat the same legs, are told apart by `progress_m`,
/// an estimate of the distance driven along the route so far: a leg scores its distance from
/// `at` plus a tenth of the mismatch between progress_m and the route distance at the foot of
/// the perpendicular, so that an estimate a few tens of metres off still picks the right lap
/// and a leg a few metres nearer still wins within it. Leg 0 is the lead-in to the first point.
std::size_t resume_leg(const std::vector<Point2>& route, Point2 at, double progress_m);

class BhvWaypoint : public helm::Behaviour {
 public:
  BhvWaypoint(std::string name, const WaypointParams& params);  ///< validates params

  /// Replaces the route (a new waypoint task); the lead-in restarts from the next tick.
  void assign(const std::vector<Point2>& points, int laps, double speed_mps);
  /// Takes over a route someone else was driving (a follower that heads the convoy once its
  /// leader is gone): as assign(), but from the leg resume_leg() finds for `at` and
  /// `progress_m`, on that leg's track line, instead of from the first point.
  void resume(const std::vector<Point2>& points, int laps, double speed_mps, Point2 at,
              double progress_m);

  /// Drives on at another speed (the route and the leg stay).
  void set_speed_mps(double speed_mps) { params_.speed_mps = speed_mps; }

  helm::BehaviourOutput tick(const helm::HelmContext& ctx, helm::UtilityGrid& grid) override;
  void on_run_start() override;

  /// Index of the waypoint being driven to, over the whole route (laps unrolled).
  std::size_t leg_index() const { return leg_; }
  std::size_t route_size() const { return route_.size(); }
  bool finished() const { return leg_ >= route_.size(); }

 private:
  void build_route();

  WaypointParams params_;
  std::vector<Point2> route_;  ///< the points of every lap, in order
  std::size_t leg_ = 0;
  bool have_leg_start_ = false;
  bool keep_leg_start_ = false;  ///< resume(): the next run start keeps leg_start_
  Point2 leg_start_;
  double last_range_m_ = -1.0;
};

}  // namespace convoy::behaviours
