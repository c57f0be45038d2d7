#pragma once
// How close every pair of hulls comes, one sample at a time: the record of a whole run
// (measure_separation over tracks) and of a process that sees every hull's true position
// as it goes (the sim server), by the same rule and without keeping tracks.

#include <cstddef>
#include <string>
#include <vector>

#include "convoy/common/point2.h"

namespace convoy {

/// Two hulls closer than this (centre to centre) are in collision: the metrics' default
/// (MetricsParams::collision_distance_m) and the sim server's.
inline constexpr double kCollisionDistanceM = 1.0;

/// One pair's entry into collision (closer than MetricsParams::collision_distance_m), for
/// finding out who collided, when and how close they came.
struct CollisionEvent {
  double start_s = 0.0;           ///< first sample of the pair inside the distance
  double end_s = 0.0;             ///< last sample inside it
  std::string a, b;               ///< the two vehicles' names, a before b in convoy order
  double min_separation_m = 0.0;  ///< closest the pair came during the event
};

/// How close every pair of hulls came over a run.
struct SeparationSummary {
  double min_separation_m = 0.0;     ///< +inf with fewer than two tracks
  double min_separation_t_s = 0.0;   ///< when (the first sample at that distance)
  std::string closest_a, closest_b;  ///< who, a before b in track order
  int collisions = 0;                ///< pair entries into collision; in one at t0 counts
  std::vector<CollisionEvent> collision_events;  ///< one per counted collision, by start time
};

/// Feeds samples of every hull's position (the same hulls, in the same order, each time)
/// and keeps the SeparationSummary of what it was fed.
class SeparationWatch {
 public:
  /// `names` label the hulls; throws std::invalid_argument for a negative or non-finite
  /// collision distance.
  SeparationWatch(std::vector<std::string> names, double collision_distance_m);

  /// The hulls at t_s; throws std::invalid_argument unless there is one position per name.
  /// A non-finite position takes part in no pair at that sample.
  void add(double t_s, const std::vector<Point2>& positions);

  const SeparationSummary& summary() const { return summary_; }

 private:
  std::vector<std::string> names_;
  double collision_distance_m_;
  std::vector<bool> in_collision_;       ///< per pair (a, b), a < b, row-major
  std::vector<std::size_t> open_event_;  ///< per pair: its event in summary_.collision_events
  SeparationSummary summary_;
};

}  // namespace convoy
