#pragma once
// The leader's recorded trail as a polyline with cumulative arc length, and the projection of
// a position onto it (the arc length of its closest point). The convoy metrics measure range
// along this trail, not in a straight line.
//
// The trail starts at the leader's first position (arc 0) and grows by extend() as the
// leader's samples arrive; it never includes a future position. Before its start it is
// continued by a straight ray backwards along the leader's first heading, with negative arc
// length, so a vehicle lined up behind the leader's start gets its true distance behind.
//
// The trail overlaps itself when the leader runs a circuit more than once, so a global
// nearest point is ambiguous. project_near() therefore searches only the segments whose arc
// interval meets [previous arc - behind, previous arc + ahead]; project_global() searches the
// whole trail and is meant only to initialise. A vertex is committed only once the leader is
// kMinVertexSpacing_m (1 cm) from the last one; until then its newest position is a tail
// vertex that the next sample replaces. So a leader at rest does not grow the trail, and a
// window never holds more than about its width / 1 cm segments.

#include <optional>
#include <vector>

namespace convoy::metrics {

/// Where a position projects onto the trail.
struct TrailProjection {
  int segment = -1;            ///< index of the segment from vertex j to j+1; -1 is the ray
  double fraction = 0.0;       ///< in [0, 1] along the segment; 0 on the ray
  double arc_m = 0.0;          ///< arc length of the closest point (negative on the ray)
  double cross_track_m = 0.0;  ///< distance from the position to the closest point, >= 0
};

class LeaderTrail {
 public:
  static constexpr double kMinVertexSpacing_m = 0.01;

  /// Starts the trail at the leader's first position, heading and speed.
  LeaderTrail(double x_m, double y_m, double heading_deg, double speed_mps);

  /// Appends the leader's next recorded position and speed.
  void extend(double x_m, double y_m, double speed_mps);

  /// Arc length of the leader's newest position (the trail's end).
  double end_arc_m() const;

  /// Closest point over the whole trail. Ties go to the lowest arc.
  TrailProjection project_global(double x_m, double y_m) const;

  /// Closest point over the segments whose arc interval meets
  /// [previous.arc_m - behind_m, previous.arc_m + ahead_m] (negative widths count as 0), the
  /// ray included when that interval reaches below 0. previous must come from this trail; it
  /// stays valid as the trail grows, since segments are never removed. Ties go to the point
  /// nearest previous.arc_m. Cost is at most proportional to the segments in the window, and
  /// usually logarithmic: stretches provably farther than the best so far are skipped.
  /// With a (finite) heading_deg, only segments whose direction is within 90 deg of it count
  /// when the window holds any: a vehicle driving back along a stretch the leader drove the
  /// other way (a lead-in beside the circuit) then stays on the stretch it really follows.
  TrailProjection project_near(double x_m, double y_m, const TrailProjection& previous,
                               double behind_m, double ahead_m,
                               std::optional<double> heading_deg = std::nullopt) const;

  /// Where the trail comes within max_distance_m of the position, in stretches (runs of
  /// consecutive segments that close, the ray included): the closest point of the stretch
  /// whose closest point's arc is nearest near_arc_m. With a (finite) heading_deg, only
  /// segments within 90 deg of it count when any stretch has one. nullopt when no part of
  /// the trail is that close. Scans the whole trail: for re-finding a vehicle that the window
  /// of project_near() lost (one that joined the trail far from where it started, say onto a
  /// stretch the leader drove a lap earlier beside the one it follows).
  std::optional<TrailProjection> project_within(double x_m, double y_m, double max_distance_m,
                                                double near_arc_m,
                                                std::optional<double> heading_deg) const;

  /// The leader's speed when it was at projection p, interpolated along the segment; on the
  /// ray, the leader's first speed.
  double speed_at(const TrailProjection& p) const;

  /// Number of vertices, the tail included.
  int vertex_count() const;

 private:
  struct Vertex {
    double x_m;
    double y_m;
    double arc_m;
    double speed_mps;
  };
  // A candidate closest point while scanning, before the square root.
  struct Hit {
    int segment;
    double fraction;  // on the ray (segment -1): metres behind the start
    double distance2_m2;
  };

  Hit hit_on_ray(double x_m, double y_m) const;
  Hit hit_on_segment(double x_m, double y_m, int j) const;
  double arc_of(const Hit& h) const;
  /// Whether the hit's segment (or the ray) points within 90 deg of (east, north).
  bool agrees(const Hit& h, double east, double north) const;
  TrailProjection to_projection(const Hit& h) const;

  double back_x_ = 0.0;  // unit vector of the ray, opposite the first heading
  double back_y_ = 0.0;
  std::vector<Vertex> vertices_;  // the last one is the tail when has_tail_
  bool has_tail_ = false;
};

}  // namespace convoy::metrics
