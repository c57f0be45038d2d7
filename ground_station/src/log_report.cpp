#include "convoy/gs/log_report.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>
#include <stdexcept>

#include "convoy/common/angles.h"

namespace convoy::gs {

namespace {

metrics::TrackSample interpolate(const fleet::NodeReport& a, const fleet::NodeReport& b, double t) {
  const double span = b.stamp_s - a.stamp_s;
  const double f = span > 0.0 ? std::clamp((t - a.stamp_s) / span, 0.0, 1.0) : 0.0;
  const double dpsi = wrap_deg_180(b.heading_deg - a.heading_deg);
  return {t, a.x_m + f * (b.x_m - a.x_m), a.y_m + f * (b.y_m - a.y_m),
          wrap_deg_360(a.heading_deg + f * dpsi), a.speed_mps + f * (b.speed_mps - a.speed_mps)};
}

// The longest chain of fresh statuses from a fresh leader.
std::vector<std::string> order_at(const std::map<std::string, fleet::ConvoyStatus>& latest,
                                  double now_s, double stale_s) {
  std::vector<std::string> best;
  for (const auto& [name, s] : latest) {
    if (s.role != fleet::Role::kLeader || now_s - s.stamp_s > stale_s) continue;
    std::vector<std::string> chain{name};
    while (true) {
      const fleet::ConvoyStatus* next = nullptr;
      for (const auto& [other, f] : latest) {
        if (f.role != fleet::Role::kFollower || now_s - f.stamp_s > stale_s ||
            f.target != chain.back() ||
            std::find(chain.begin(), chain.end(), other) != chain.end()) {
          continue;
        }
        if (next == nullptr || f.rank < next->rank) next = &f;
      }
      if (next == nullptr) break;
      chain.push_back(next->vehicle);
    }
    if (chain.size() > best.size()) best = chain;
  }
  return best;
}

// Node reports come every 0.5 sim s: longer without one is a gap in the log.
constexpr double kGapS = 2.0;
// At most this many track samples in one report: twenty vehicles for 13.9 hours at 0.5 s.
constexpr double kMaxTrackSamples = 2e6;

bool names_each_once(std::vector<std::string> names) {
  std::sort(names.begin(), names.end());
  return std::adjacent_find(names.begin(), names.end()) == names.end();
}

}  // namespace

std::vector<metrics::OrderChange> order_changes(const std::vector<fleet::ConvoyStatus>& statuses,
                                                const std::vector<std::string>& chain,
                                                double min_lasting_s, double stale_s) {
  std::vector<metrics::OrderChange> out;
  std::map<std::string, fleet::ConvoyStatus> latest;
  std::vector<std::string> current;  // the order in force
  bool formed = false;               // the chain formed once: from then on, every change counts
  std::vector<std::string> candidate;
  double candidate_since_s = 0.0;
  const auto index_of = [&chain](const std::string& name) {
    return static_cast<std::size_t>(std::find(chain.begin(), chain.end(), name) - chain.begin());
  };
  for (const fleet::ConvoyStatus& s : statuses) {
    latest[s.vehicle] = s;
    std::vector<std::string> now = order_at(latest, s.stamp_s, stale_s);
    now.erase(std::remove_if(now.begin(), now.end(),
                             [&](const std::string& n) { return index_of(n) >= chain.size(); }),
              now.end());
    if (!formed) {
      if (now == chain) {
        current = now;
        formed = true;
      }
      continue;
    }
    if (now != candidate) {
      candidate = now;
      candidate_since_s = s.stamp_s;
    }
    if (candidate != current && s.stamp_s - candidate_since_s >= min_lasting_s) {
      metrics::OrderChange c;
      c.t_s = candidate_since_s;
      for (const std::string& n : candidate) c.order.push_back(index_of(n));
      out.push_back(std::move(c));
      current = candidate;
    }
  }
  return out;
}

metrics::RunResult report_from_log(const FleetLog& log, const ReportOptions& options) {
  const auto wall_start = std::chrono::steady_clock::now();
  double start_s = -1.0;
  double end_s = -1.0;
  std::vector<std::string> chain;
  std::map<std::string, std::vector<fleet::NodeReport>> reports;
  std::vector<fleet::ConvoyStatus> statuses;
  for (const LoggedMessage& m : log.messages) {
    if (const auto* t = std::get_if<fleet::Task>(&m.message)) {
      if (t->kind == fleet::TaskKind::kWaypoint && start_s < 0.0) start_s = t->posted_s;
      // A chain naming a vehicle twice is no convoy's (and would sample its tracks twice over).
      if (t->chain.size() > chain.size() && names_each_once(t->chain)) chain = t->chain;
    } else if (const auto* s = std::get_if<fleet::ConvoyStatus>(&m.message)) {
      if (end_s < 0.0 && s->route_complete) end_s = s->stamp_s;
      statuses.push_back(*s);
    } else if (const auto* n = std::get_if<fleet::NodeReport>(&m.message)) {
      reports[n->vehicle].push_back(*n);
    }
  }
  if (reports.empty()) throw std::runtime_error("report: the log holds no node report");
  // A log started after the task (another ground station posted it) covers what it heard.
  if (start_s < 0.0) start_s = 1e18;
  double last_report_s = 0.0;
  for (auto& [name, list] : reports) {
    std::sort(list.begin(), list.end(),
              [](const auto& a, const auto& b) { return a.stamp_s < b.stamp_s; });
    last_report_s = std::max(last_report_s, list.back().stamp_s);
  }
  if (start_s > 1e17) {
    start_s = last_report_s;
    for (const auto& [name, list] : reports) start_s = std::min(start_s, list.front().stamp_s);
  }
  if (end_s < 0.0) end_s = last_report_s;
  // Every track is sampled over [start_s, end_s]: a log whose stamps span more than any run
  // (a corrupt or hostile file) would take all memory; say so instead.
  const double samples_per_track = (end_s - start_s) / options.sample_period_s;
  if (!(samples_per_track * static_cast<double>(reports.size()) <= kMaxTrackSamples)) {
    throw std::runtime_error("report: the log's stamps span " + std::to_string(start_s) + " to " +
                             std::to_string(end_s) + " s for " + std::to_string(reports.size()) +
                             " vehicles: more than any run (a corrupt log?)");
  }

  const std::size_t samples = end_s - start_s + 1e-9 >= 0.0
                                  ? static_cast<std::size_t>(std::floor((end_s - start_s + 1e-9) /
                                                                        options.sample_period_s)) +
                                        1
                                  : 0;

  metrics::RunResult r;
  r.policy = header_policy(log.header);
  r.agents = log.header.vehicles();
  r.seed = log.header.seed();
  r.ideal_range_m = log.header.ideal_range_m();
  r.chain = chain;
  r.sim_seconds = end_s;

  auto track_of = [&](const std::string& name) {
    metrics::VehicleTrack track;
    track.name = name;
    const auto it = reports.find(name);
    if (it == reports.end()) return track;
    const auto& list = it->second;
    std::size_t j = 0;
    // Counted, not stepped until t passes end_s: at stamps too large for the period's bits
    // (a hostile log) t would stand still and the loop never end.
    for (std::size_t i = 0; i < samples; ++i) {
      const double t = start_s + static_cast<double>(i) * options.sample_period_s;
      while (j + 1 < list.size() && list[j + 1].stamp_s <= t) ++j;
      const fleet::NodeReport& a = list[j];
      const fleet::NodeReport& b = j + 1 < list.size() ? list[j + 1] : list[j];
      metrics::TrackSample sample = interpolate(a, b, t);
      // Filled in across a silence longer than a few report periods: a gap in what was heard.
      if (b.stamp_s - a.stamp_s > kGapS) sample.gap_s = t - a.stamp_s;
      track.samples.push_back(sample);
    }
    return track;
  };
  for (const std::string& name : chain) r.tracks.push_back(track_of(name));
  for (const auto& [name, list] : reports) {
    if (std::find(chain.begin(), chain.end(), name) == chain.end())
      r.tracks.push_back(track_of(name));
  }
  bool all_tracked = true;
  for (std::size_t k = 0; k < chain.size(); ++k) all_tracked &= !r.tracks[k].samples.empty();
  r.convoy_formed = all_tracked && static_cast<int>(chain.size()) == r.agents && r.agents >= 2;
  if (chain.size() >= 2 && all_tracked) {
    metrics::MetricsParams mp;
    mp.ideal_range_m = r.ideal_range_m;
    const std::vector<metrics::VehicleTrack> ordered(
        r.tracks.begin(), r.tracks.begin() + static_cast<std::ptrdiff_t>(chain.size()));
    std::stable_sort(statuses.begin(), statuses.end(),
                     [](const auto& a, const auto& b) { return a.stamp_s < b.stamp_s; });
    r.metrics = metrics::compute_convoy_metrics(ordered, mp, order_changes(statuses, chain));
  }
  // The run's own wall time, from its warp (the report's computing time otherwise).
  r.wall_seconds =
      log.header.warp() > 0.0
          ? end_s / log.header.warp()
          : std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  return r;
}

}  // namespace convoy::gs
