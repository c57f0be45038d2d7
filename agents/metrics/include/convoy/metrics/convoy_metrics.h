#pragma once
// Convoy metrics of one run (paper Section V, convoy-facts section 4), from the recorded tracks
// of every vehicle in convoy order. Pure code: no middleware, no I/O.
//
// convoy_order[0] is the leader; convoy_order[k], k = 1..N-1, is follower k, whose target is
// convoy_order[k-1]. All tracks are sampled at the same times. With r_d = ideal_range_m:
//
//   I_s,k  = (L_0 - k r_d) / L_k                       (Eq. 5; L = sum of sample-to-sample
//                                                       distances)
//   I_t,k  = sum|dpsi_0| / sum|dpsi_k|                 (Eq. 6; dpsi wrapped to (-180, 180])
//   r_e,k  = (s_{k-1} - s_k) - r_d                     (> 0: lagging)
//   u_e,k  = U_0(s_k) - u_k
//   PTIC_k = fraction of samples with follower k in range
//
// s_j(i) is the arc length of vehicle j's closest point on the leader's trail recorded up to
// sample i (LeaderTrail); the leader's own s_0(i) is the trail's end. Each vehicle's projection
// is tracked from sample to sample within +-(projection_window_m + the distance the vehicle
// moved since the last sample) of arc around the previous one, so a circuit run twice never
// projects onto the earlier lap; only the first sample searches the whole (then one-point)
// trail. A vehicle under way (speed >= heading_gate_speed_mps) projects only onto trail within
// 90 deg of its heading when the window holds any, so one driving back beside a stretch the
// leader drove the other way is not taken to be reversing along it. U_0(s) is the leader's
// speed when it was at arc s.
//
// A follower whose windowed projection is farther than max_cross_track_m from it, while some
// other part of the trail is within that distance, is re-found there: on the part whose arc is
// nearest its slot (its target's arc - r_d). A follower that joins the trail far along from
// where it started (onto a stretch beside the lead-in, a lap after it) is then measured where
// it is, not on the stretch its window was stuck on.
//
// Off the trail: a vehicle always gets a projection, however far it is from the trail, and r_e
// stays the along-trail error. A follower counts as in range when |r_e| <= in_range_tolerance_m
// and its distance from the trail is <= max_cross_track_m, so one abeam of its slot is not.
//
// Zero denominators: I_s (L_k = 0), I_t (follower never turned) and the string stability ratio
// (previous follower's max |r_e| = 0) are 1 when the numerator is <= 0 too (nothing to do,
// nothing done), and +infinity otherwise.

#include <optional>
#include <string>
#include <vector>

#include "convoy/common/separation_watch.h"

namespace convoy::metrics {

using convoy::CollisionEvent;
using convoy::SeparationSummary;

struct TrackSample {
  double t_s = 0.0;
  double x_m = 0.0;          ///< east
  double y_m = 0.0;          ///< north
  double heading_deg = 0.0;  ///< compass, clockwise from north
  double speed_mps = 0.0;
  /// Seconds since the vehicle was last really heard when this sample is filled in across a
  /// gap in what was recorded (a log's network cut); 0 for a heard sample. Its projection is
  /// then searched over as much trail as it could have driven meanwhile (max_gap_speed_mps).
  double gap_s = 0.0;
};

struct VehicleTrack {
  std::string name;
  std::vector<TrackSample> samples;
};

struct MetricsParams {
  double ideal_range_m = 7.0;         ///< r_d: desired range to the target along the trail
  double in_range_tolerance_m = 4.0;  ///< in range when |r_e| <= this
  double collision_distance_m = kCollisionDistanceM;  ///< a pair closer is in collision
  double projection_window_m = 20.0;  ///< arc searched each side of the previous projection
  double max_cross_track_m = 11.0;    ///< farther off the trail is never in range
  /// A vehicle at least this fast projects only onto trail within 90 deg of its heading.
  double heading_gate_speed_mps = 0.3;
  /// After a gap of gap_s, the projection window grows by gap_s times this (faster than any
  /// hull here), so a vehicle heard again is found where it really is along the trail.
  double max_gap_speed_mps = 3.0;
  /// Throws convoy::ConfigError naming prefix.<field> and the value.
  void validate(const std::string& prefix = "metrics") const;
};

struct FollowerMetrics {
  int k = 0;  ///< position in the convoy, 1..N-1
  std::string name;
  double I_s = 0.0;   ///< straightness index, Eq. 5
  double I_t = 0.0;   ///< turning index, Eq. 6
  double ptic = 0.0;  ///< fraction of samples in range, [0, 1]
  double mean_abs_range_error_m = 0.0;
  double max_abs_range_error_m = 0.0;
  double mean_abs_speed_error_mps = 0.0;
  /// max|r_e| of follower k over that of follower k-1; 1 for k = 1.
  double string_stability_ratio = 1.0;
  /// The same two from ConvoyMetrics::formed_s on (the running convoy, formation left out):
  /// 0 and, for k >= 2, +infinity when the convoy never formed.
  double formed_max_abs_range_error_m = 0.0;
  double formed_string_stability_ratio = 1.0;
  double path_length_m = 0.0;  ///< L_k
};

/// One follower at one sample, for the time-series plots (paper Fig. 8).
struct SeriesPoint {
  double t_s = 0.0;
  double range_error_m = 0.0;    ///< r_e
  double speed_error_mps = 0.0;  ///< u_e
  double cross_track_m = 0.0;    ///< distance from the leader's trail
  bool in_range = false;
};

/// Separation of every pair of tracks, in or out of the convoy, at each sample. Tracks as for
/// compute_convoy_metrics (same sample times, finite fields), but any order and any count;
/// throws std::invalid_argument the same way when they are not.
SeparationSummary measure_separation(const std::vector<VehicleTrack>& tracks,
                                     double collision_distance_m);

struct ConvoyMetrics {
  double leader_path_length_m = 0.0;       ///< L_0
  std::vector<FollowerMetrics> followers;  ///< followers[k-1] is follower k
  double all_I_s = 0.0;                    ///< mean of the followers' I_s
  double all_I_t = 0.0;                    ///< mean of the followers' I_t
  double all_ptic = 0.0;  ///< fraction of samples with every follower in range at once
  /// When the convoy formed: the first sample with every follower in range at once (none when
  /// that never happened).
  std::optional<double> formed_s;
  double min_separation_m = 0.0;     ///< closest any two vehicles came, leader included
  double min_separation_t_s = 0.0;   ///< when
  std::string closest_a, closest_b;  ///< who, a before b in convoy order
  int collisions = 0;  ///< pair entries into collision; a pair already in one at t0 counts
  std::vector<CollisionEvent> collision_events;  ///< one per counted collision, by start time
  std::vector<std::vector<SeriesPoint>> series;  ///< series[k-1][i]: follower k, sample i
  std::vector<bool> all_in_range;                ///< per sample: every follower in range
  std::vector<double> times_s;                   ///< per sample
};

/// Each follower's max |r_e| over the samples at or after from_s, and the string stability
/// ratio of those peaks (k over k-1; 1 for k = 1; zero denominators as in the header): how a
/// disturbance from that time on spreads down the convoy, e.g. the leader halted by a ground
/// command. A window with no sample gives peaks 0 and ratios 1.
struct WindowPeaks {
  double from_s = 0.0;
  std::vector<double> max_abs_range_error_m;   ///< [k-1]: follower k
  std::vector<double> string_stability_ratio;  ///< [k-1]: follower k
};
WindowPeaks range_error_peaks_from(const ConvoyMetrics& metrics, double from_s);

/// From t_s on, the convoy runs in `order` (indices into the tracks; order[0] leads), e.g.
/// after a vehicle cut off from the network rejoined at the tail, or a follower took over the
/// route from a lost leader. Position k is then measured against whoever is at k-1 in that
/// order; a position the order does not fill is out of range. When the leader changes, the
/// trail becomes the new leader's whole track (it drove the old leader's trail before) and every
/// vehicle is projected onto it afresh.
struct OrderChange {
  double t_s = 0.0;
  std::vector<std::size_t> order;
};

/// Computes every metric of one run in O(samples x (vehicles^2 + window)). Validates params
/// (ConfigError) and throws std::invalid_argument, naming the track and sample, when there are
/// fewer than 2 tracks, no samples, sample counts or times that differ between tracks (by more
/// than 1e-6 s), times that do not strictly increase, or a non-finite sample field; and when a
/// change's order names a track twice or one that does not exist, or changes are not in time
/// order. Without changes the order is the tracks' own throughout. Followers' metrics are per
/// position k: followers[k-1].name is the vehicle at k in the initial order; I_s and I_t are
/// those of the tracks in the initial order.
ConvoyMetrics compute_convoy_metrics(const std::vector<VehicleTrack>& convoy_order,
                                     const MetricsParams& params,
                                     const std::vector<OrderChange>& changes = {});

}  // namespace convoy::metrics
