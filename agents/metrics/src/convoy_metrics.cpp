#include "convoy/metrics/convoy_metrics.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>

#include "convoy/common/angles.h"
#include "convoy/common/validation.h"
#include "convoy/metrics/trail_projection.h"

namespace convoy::metrics {
namespace {

constexpr double kTimeTolerance_s = 1e-6;
constexpr double kInf = std::numeric_limits<double>::infinity();

[[noreturn]] void fail(const std::string& what) {
  throw std::invalid_argument("compute_convoy_metrics: " + what);
}

std::string where(const VehicleTrack& track, std::size_t i) {
  return "track '" + track.name + "' sample " + std::to_string(i);
}

void require_finite_field(const VehicleTrack& track, std::size_t i, const char* field,
                          double value) {
  if (!std::isfinite(value)) {
    fail(where(track, i) + ": " + field + " = " + format_value(value) + " is not finite");
  }
}

void validate_tracks(const std::vector<VehicleTrack>& tracks) {
  if (tracks.size() < 2) {
    fail("needs a leader and at least one follower, got " + std::to_string(tracks.size()) +
         " track(s)");
  }
  const VehicleTrack& leader = tracks.front();
  if (leader.samples.empty()) fail("track '" + leader.name + "' has no samples");
  for (const VehicleTrack& track : tracks) {
    if (track.samples.size() != leader.samples.size()) {
      fail("track '" + track.name + "' has " + std::to_string(track.samples.size()) +
           " samples, leader '" + leader.name + "' has " + std::to_string(leader.samples.size()));
    }
    for (std::size_t i = 0; i < track.samples.size(); ++i) {
      const TrackSample& s = track.samples[i];
      require_finite_field(track, i, "t_s", s.t_s);
      require_finite_field(track, i, "x_m", s.x_m);
      require_finite_field(track, i, "y_m", s.y_m);
      require_finite_field(track, i, "heading_deg", s.heading_deg);
      require_finite_field(track, i, "speed_mps", s.speed_mps);
      const double t0 = leader.samples[i].t_s;
      if (std::abs(s.t_s - t0) > kTimeTolerance_s) {
        fail(where(track, i) + ": t_s = " + format_value(s.t_s) + " differs from the leader's " +
             format_value(t0));
      }
      if (i > 0 && !(s.t_s > track.samples[i - 1].t_s)) {
        fail(where(track, i) + ": t_s = " + format_value(s.t_s) + " does not increase from " +
             format_value(track.samples[i - 1].t_s));
      }
    }
  }
}

double distance_m(const TrackSample& a, const TrackSample& b) {
  return std::hypot(a.x_m - b.x_m, a.y_m - b.y_m);
}

double path_length_m(const VehicleTrack& track) {
  double sum = 0.0;
  for (std::size_t i = 1; i < track.samples.size(); ++i) {
    sum += distance_m(track.samples[i - 1], track.samples[i]);
  }
  return sum;
}

double total_turning_deg(const VehicleTrack& track) {
  double sum = 0.0;
  for (std::size_t i = 1; i < track.samples.size(); ++i) {
    sum += std::abs(wrap_deg_180(track.samples[i].heading_deg - track.samples[i - 1].heading_deg));
  }
  return sum;
}

// num / den with the header's rule for a zero denominator.
double guarded_ratio(double num, double den) {
  if (den > 0.0) return num / den;
  return num <= 0.0 ? 1.0 : kInf;
}

}  // namespace

void MetricsParams::validate(const std::string& p) const {
  require_positive(p + ".ideal_range_m", ideal_range_m);
  require_non_negative(p + ".in_range_tolerance_m", in_range_tolerance_m);
  require_non_negative(p + ".max_gap_speed_mps", max_gap_speed_mps);
  require_non_negative(p + ".collision_distance_m", collision_distance_m);
  require_positive(p + ".projection_window_m", projection_window_m);
  require_non_negative(p + ".heading_gate_speed_mps", heading_gate_speed_mps);
  require_positive(p + ".max_cross_track_m", max_cross_track_m);
}

namespace {

// Tracks already validated.
SeparationSummary separation_of(const std::vector<VehicleTrack>& tracks,
                                double collision_distance_m) {
  std::vector<std::string> names;
  for (const VehicleTrack& t : tracks) names.push_back(t.name);
  SeparationWatch watch(std::move(names), collision_distance_m);
  if (tracks.size() < 2) return watch.summary();
  std::vector<Point2> at(tracks.size());
  for (std::size_t i = 0; i < tracks.front().samples.size(); ++i) {
    for (std::size_t v = 0; v < tracks.size(); ++v) {
      at[v] = {tracks[v].samples[i].x_m, tracks[v].samples[i].y_m};
    }
    watch.add(tracks.front().samples[i].t_s, at);
  }
  return watch.summary();
}

}  // namespace

SeparationSummary measure_separation(const std::vector<VehicleTrack>& tracks,
                                     double collision_distance_m) {
  require_non_negative("collision_distance_m", collision_distance_m);
  if (tracks.size() < 2) return separation_of(tracks, collision_distance_m);
  validate_tracks(tracks);
  return separation_of(tracks, collision_distance_m);
}

ConvoyMetrics compute_convoy_metrics(const std::vector<VehicleTrack>& convoy_order,
                                     const MetricsParams& params,
                                     const std::vector<OrderChange>& changes) {
  params.validate();
  validate_tracks(convoy_order);
  for (std::size_t c = 0; c < changes.size(); ++c) {
    std::vector<bool> seen(convoy_order.size(), false);
    if (c > 0 && changes[c].t_s < changes[c - 1].t_s) {
      throw std::invalid_argument("convoy metrics: order changes out of time order at change " +
                                  std::to_string(c));
    }
    for (const std::size_t v : changes[c].order) {
      if (v >= convoy_order.size() || seen[v]) {
        throw std::invalid_argument(
            "convoy metrics: order change " + std::to_string(c) + " names track " +
            std::to_string(v) + (v >= convoy_order.size() ? ", which does not exist" : " twice"));
      }
      seen[v] = true;
    }
  }

  const std::size_t vehicles = convoy_order.size();
  const std::size_t followers = vehicles - 1;
  const std::size_t samples = convoy_order.front().samples.size();
  const VehicleTrack& leader = convoy_order.front();
  const double r_d = params.ideal_range_m;

  ConvoyMetrics out;
  out.leader_path_length_m = path_length_m(leader);
  out.times_s.reserve(samples);
  out.all_in_range.reserve(samples);
  out.series.assign(followers, {});
  for (auto& s : out.series) s.reserve(samples);

  const TrackSample& first = leader.samples.front();
  LeaderTrail trail(first.x_m, first.y_m, first.heading_deg, first.speed_mps);
  // Projections and arcs are per vehicle (track index); r_e per position in the current order.
  std::vector<TrailProjection> projection(vehicles);
  std::vector<double> arc_m(vehicles, 0.0);
  std::vector<std::size_t> order(vehicles);
  for (std::size_t v = 0; v < vehicles; ++v) order[v] = v;
  std::size_t next_change = 0;
  bool fresh = true;  // project every vehicle onto the whole trail at this sample
  std::vector<std::size_t> in_range_count(followers, 0);
  std::vector<double> sum_abs_re(followers, 0.0);
  std::vector<double> max_abs_re(followers, 0.0);
  std::vector<double> sum_abs_ue(followers, 0.0);
  std::size_t all_in_range_count = 0;

  for (std::size_t i = 0; i < samples; ++i) {
    const double t_s = leader.samples[i].t_s;
    while (next_change < changes.size() && changes[next_change].t_s <= t_s + 1e-9) {
      const std::vector<std::size_t>& next = changes[next_change++].order;
      if (!next.empty() && next.front() != order.front()) {
        // A new leader: its whole track so far is the trail.
        const VehicleTrack& lead = convoy_order[next.front()];
        trail = LeaderTrail(lead.samples[0].x_m, lead.samples[0].y_m, lead.samples[0].heading_deg,
                            lead.samples[0].speed_mps);
        for (std::size_t j = 1; j < i; ++j) {
          trail.extend(lead.samples[j].x_m, lead.samples[j].y_m, lead.samples[j].speed_mps);
        }
        fresh = true;
      }
      order = next;
    }
    if (order.empty()) order.push_back(0);
    const TrackSample& lead = convoy_order[order.front()].samples[i];
    if (i > 0) trail.extend(lead.x_m, lead.y_m, lead.speed_mps);
    arc_m[order.front()] = trail.end_arc_m();

    // In convoy order, so that a follower's target is placed before it; unplaced ones last.
    std::vector<std::size_t> visit(order.begin() + 1, order.end());
    for (std::size_t v = 0; v < vehicles; ++v) {
      if (std::find(order.begin(), order.end(), v) == order.end()) visit.push_back(v);
    }
    for (std::size_t at = 0; at < visit.size(); ++at) {
      const std::size_t v = visit[at];
      const TrackSample& me = convoy_order[v].samples[i];
      if (fresh) {
        projection[v] = trail.project_global(me.x_m, me.y_m);
      } else {
        // Widen the window by the step so a coarsely sampled vehicle cannot outrun it.
        const double w = params.projection_window_m +
                         distance_m(convoy_order[v].samples[i - 1], me) +
                         me.gap_s * params.max_gap_speed_mps;
        const std::optional<double> heading = me.speed_mps >= params.heading_gate_speed_mps
                                                  ? std::optional<double>(me.heading_deg)
                                                  : std::nullopt;
        projection[v] = trail.project_near(me.x_m, me.y_m, projection[v], w, w, heading);
        // Off the trail where the window looked, but on it elsewhere (a follower that joined
        // a stretch far along from where it started): the place nearest its slot behind its
        // target counts.
        if (projection[v].cross_track_m > params.max_cross_track_m && at + 1 < order.size()) {
          const double slot_m = arc_m[order[at]] - params.ideal_range_m;
          if (const auto found =
                  trail.project_within(me.x_m, me.y_m, params.max_cross_track_m, slot_m, heading)) {
            projection[v] = *found;
          }
        }
      }
      arc_m[v] = projection[v].arc_m;
    }
    fresh = false;

    bool all_in = true;
    for (std::size_t k = 1; k < vehicles; ++k) {
      const std::size_t f = k - 1;
      if (k >= order.size()) {  // nobody at this position now
        out.series[f].push_back({t_s, 0.0, 0.0, 0.0, false});
        all_in = false;
        continue;
      }
      const std::size_t v = order[k];
      const TrackSample& me = convoy_order[v].samples[i];
      const double r_e = (arc_m[order[k - 1]] - arc_m[v]) - r_d;
      const double u_e = trail.speed_at(projection[v]) - me.speed_mps;
      const bool in_range = std::abs(r_e) <= params.in_range_tolerance_m &&
                            projection[v].cross_track_m <= params.max_cross_track_m;
      out.series[f].push_back({t_s, r_e, u_e, projection[v].cross_track_m, in_range});
      sum_abs_re[f] += std::abs(r_e);
      max_abs_re[f] = std::max(max_abs_re[f], std::abs(r_e));
      sum_abs_ue[f] += std::abs(u_e);
      if (in_range) ++in_range_count[f];
      all_in = all_in && in_range;
    }
    out.times_s.push_back(t_s);
    out.all_in_range.push_back(all_in);
    if (all_in) ++all_in_range_count;
    if (all_in && !out.formed_s) out.formed_s = t_s;
  }

  SeparationSummary sep = separation_of(convoy_order, params.collision_distance_m);
  out.min_separation_m = sep.min_separation_m;
  out.min_separation_t_s = sep.min_separation_t_s;
  out.closest_a = std::move(sep.closest_a);
  out.closest_b = std::move(sep.closest_b);
  out.collisions = sep.collisions;
  out.collision_events = std::move(sep.collision_events);

  const double n = static_cast<double>(samples);
  const double leader_turning_deg = total_turning_deg(leader);
  out.followers.reserve(followers);
  for (std::size_t k = 1; k < vehicles; ++k) {
    const std::size_t f = k - 1;
    FollowerMetrics m;
    m.k = static_cast<int>(k);
    m.name = convoy_order[k].name;
    m.path_length_m = path_length_m(convoy_order[k]);
    m.I_s = guarded_ratio(out.leader_path_length_m - static_cast<double>(k) * r_d, m.path_length_m);
    m.I_t = guarded_ratio(leader_turning_deg, total_turning_deg(convoy_order[k]));
    m.ptic = static_cast<double>(in_range_count[f]) / n;
    m.mean_abs_range_error_m = sum_abs_re[f] / n;
    m.max_abs_range_error_m = max_abs_re[f];
    m.mean_abs_speed_error_mps = sum_abs_ue[f] / n;
    m.string_stability_ratio = k == 1 ? 1.0 : guarded_ratio(max_abs_re[f], max_abs_re[f - 1]);
    if (out.formed_s) {
      for (std::size_t i = 0; i < samples; ++i) {
        if (out.times_s[i] < *out.formed_s) continue;
        m.formed_max_abs_range_error_m =
            std::max(m.formed_max_abs_range_error_m, std::abs(out.series[f][i].range_error_m));
      }
    }
    if (k >= 2) {
      m.formed_string_stability_ratio =
          out.formed_s ? guarded_ratio(m.formed_max_abs_range_error_m,
                                       out.followers[f - 1].formed_max_abs_range_error_m)
                       : std::numeric_limits<double>::infinity();
    }
    out.all_I_s += m.I_s;
    out.all_I_t += m.I_t;
    out.followers.push_back(std::move(m));
  }
  out.all_I_s /= static_cast<double>(followers);
  out.all_I_t /= static_cast<double>(followers);
  out.all_ptic = static_cast<double>(all_in_range_count) / n;
  return out;
}

WindowPeaks range_error_peaks_from(const ConvoyMetrics& m, double from_s) {
  WindowPeaks out;
  out.from_s = from_s;
  out.max_abs_range_error_m.assign(m.series.size(), 0.0);
  out.string_stability_ratio.assign(m.series.size(), 1.0);
  for (std::size_t f = 0; f < m.series.size(); ++f) {
    for (const SeriesPoint& p : m.series[f]) {
      if (p.t_s < from_s) continue;
      out.max_abs_range_error_m[f] =
          std::max(out.max_abs_range_error_m[f], std::abs(p.range_error_m));
    }
    if (f > 0) {
      out.string_stability_ratio[f] =
          guarded_ratio(out.max_abs_range_error_m[f], out.max_abs_range_error_m[f - 1]);
    }
  }
  return out;
}

}  // namespace convoy::metrics
