#include "convoy/metrics/run_report.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include <fmt/core.h>
#include <fmt/os.h>

#include "convoy/common/data_files.h"

namespace convoy::metrics {

using behaviours::Policy;

namespace {

std::string cell(double v, bool percent) {
  if (!std::isfinite(v)) return "-";
  return percent ? fmt::format("{:.0f}%", 100.0 * v) : fmt::format("{:.2f}", v);
}

}  // namespace

const char* policy_title(Policy p) {
  switch (p) {
    case Policy::kBaseline: return "ConvoyBaseline";
    case Policy::kPd: return "ConvoyPD";
    case Policy::kPdPsc: return "ConvoyPD w/ PSC";
  }
  return "?";
}

nlohmann::json run_to_json(const RunResult& r) {
  const auto& m = r.metrics;
  nlohmann::json per_agent = nlohmann::json::array();
  for (const auto& f : m.followers) {
    per_agent.push_back(
        {{"k", f.k},
         {"name", f.name},
         {"I_s", json_number(f.I_s)},
         {"I_t", json_number(f.I_t)},
         {"ptic", json_number(f.ptic)},
         {"mean_abs_range_error_m", json_number(f.mean_abs_range_error_m)},
         {"max_abs_range_error_m", json_number(f.max_abs_range_error_m)},
         {"mean_abs_speed_error_mps", json_number(f.mean_abs_speed_error_mps)},
         {"string_stability_ratio", json_number(f.string_stability_ratio)},
         {"formed_max_abs_range_error_m", json_number(f.formed_max_abs_range_error_m)},
         {"formed_string_stability_ratio", json_number(f.formed_string_stability_ratio)}});
  }
  nlohmann::json collision_events = nlohmann::json::array();
  for (const auto& e : m.collision_events) {
    collision_events.push_back({{"start_s", e.start_s},
                                {"end_s", e.end_s},
                                {"a", e.a},
                                {"b", e.b},
                                {"min_separation_m", json_number(e.min_separation_m)}});
  }
  return {{"policy", behaviours::to_string(r.policy)},
          {"agents", r.agents},
          {"seed", r.seed},
          {"all",
           {{"I_s", json_number(m.all_I_s)},
            {"I_t", json_number(m.all_I_t)},
            {"ptic", json_number(m.all_ptic)},
            {"formed_s", m.formed_s ? nlohmann::json(*m.formed_s) : nlohmann::json(nullptr)}}},
          {"per_agent", per_agent},
          {"min_separation_m", json_number(m.min_separation_m)},
          {"collisions", m.collisions},
          {"collision_events", collision_events},
          {"convoy_formed", r.convoy_formed},
          {"chain", r.chain},
          {"sim_seconds", r.sim_seconds},
          {"wall_seconds", r.wall_seconds}};
}

void print_run_table(const RunResult& r) {
  const auto& m = r.metrics;
  std::string chain;
  for (const auto& n : r.chain) chain += (chain.empty() ? "" : " > ") + n;
  fmt::print("{} ({}), {} agents, seed {}, convoy formed by auction: {} [{}]\n",
             policy_title(r.policy), behaviours::to_string(r.policy), r.agents, r.seed,
             r.convoy_formed ? "yes" : "NO", chain);
  fmt::print("{:<6}{:>8}", "-", "All");
  for (const auto& f : m.followers) fmt::print("{:>8}", fmt::format("k = {}", f.k));
  fmt::print("\n{:<6}{:>8}", "I_s", cell(m.all_I_s, false));
  for (const auto& f : m.followers) fmt::print("{:>8}", cell(f.I_s, false));
  fmt::print("\n{:<6}{:>8}", "I_t", cell(m.all_I_t, false));
  for (const auto& f : m.followers) fmt::print("{:>8}", cell(f.I_t, false));
  fmt::print("\n{:<6}{:>8}", "PTIC", cell(m.all_ptic, true));
  for (const auto& f : m.followers) fmt::print("{:>8}", cell(f.ptic, true));
  fmt::print("\nmean |r_e| (m) ");
  for (const auto& f : m.followers) fmt::print(" {:.2f}", f.mean_abs_range_error_m);
  fmt::print("   max |r_e| (m) ");
  for (const auto& f : m.followers) fmt::print(" {:.1f}", f.max_abs_range_error_m);
  if (m.formed_s) {
    fmt::print("\nformed (all in range) at {:.1f} s; from then on max |r_e| (m) ", *m.formed_s);
    for (const auto& f : m.followers) fmt::print(" {:.1f}", f.formed_max_abs_range_error_m);
  } else {
    fmt::print("\nnever all in range at once");
  }
  fmt::print(
      "\nmin separation {:.2f} m, collisions (< 1 m) {}, {:.0f} sim s in {:.2f} wall s "
      "({:.0f}x real time)\n\n",
      m.min_separation_m, m.collisions, r.sim_seconds, r.wall_seconds,
      r.sim_seconds / std::max(r.wall_seconds, 1e-9));
  for (const auto& e : m.collision_events) {
    fmt::print("collision: {} and {} at t = {:.1f}-{:.1f} s, {:.2f} m apart at closest\n", e.a, e.b,
               e.start_s, e.end_s, e.min_separation_m);
  }
  if (!m.collision_events.empty()) fmt::print("\n");
  std::fflush(stdout);
}

nlohmann::json window_peaks_to_json(const WindowPeaks& p) {
  nlohmann::json peaks = nlohmann::json::array();
  nlohmann::json ratios = nlohmann::json::array();
  for (double v : p.max_abs_range_error_m) peaks.push_back(json_number(v));
  for (double v : p.string_stability_ratio) ratios.push_back(json_number(v));
  return {
      {"from_s", p.from_s}, {"max_abs_range_error_m", peaks}, {"string_stability_ratio", ratios}};
}

void print_window_peaks(const WindowPeaks& p) {
  fmt::print("from {:.1f} s on: max |r_e| (m) ", p.from_s);
  for (double v : p.max_abs_range_error_m) fmt::print(" {:.2f}", v);
  fmt::print("\nstring stability ratio           ");
  std::size_t worst = 0;
  for (std::size_t f = 0; f < p.string_stability_ratio.size(); ++f) {
    fmt::print(" {}", cell(p.string_stability_ratio[f], false));
    if (p.string_stability_ratio[f] > p.string_stability_ratio[worst]) worst = f;
  }
  if (!p.string_stability_ratio.empty()) {
    fmt::print("   worst {} at k = {}", cell(p.string_stability_ratio[worst], false), worst + 1);
  }
  fmt::print("\n\n");
  std::fflush(stdout);
}

void write_run_csv(const std::filesystem::path& dir, const RunResult& r) {
  const std::string policy = behaviours::to_string(r.policy);
  {
    auto out = fmt::output_file((dir / ("tracks_" + policy + ".csv")).string());
    out.print("t_s,vehicle,k,x_m,y_m,heading_deg,speed_mps\n");
    for (std::size_t k = 0; k < r.tracks.size(); ++k) {
      const int rank = k < r.chain.size() ? static_cast<int>(k) : -1;
      for (const auto& s : r.tracks[k].samples) {
        out.print("{:.2f},{},{},{:.3f},{:.3f},{:.2f},{:.3f}\n", s.t_s, r.tracks[k].name, rank,
                  s.x_m, s.y_m, s.heading_deg, s.speed_mps);
      }
    }
  }
  auto out = fmt::output_file((dir / ("range_error_" + policy + ".csv")).string());
  out.print("t_s,k,vehicle,range_error_m,speed_error_mps,in_range,all_in_range\n");
  const auto& m = r.metrics;
  for (std::size_t k = 0; k < m.series.size(); ++k) {
    for (std::size_t i = 0; i < m.series[k].size(); ++i) {
      const auto& p = m.series[k][i];
      out.print("{:.2f},{},{},{:.3f},{:.3f},{},{}\n", p.t_s, k + 1, m.followers[k].name,
                p.range_error_m, p.speed_error_mps, p.in_range ? 1 : 0, m.all_in_range[i] ? 1 : 0);
    }
  }
}

bool plot_runs(const std::filesystem::path& dir, const std::string& tool) {
  const std::filesystem::path script = find_data_file("scripts/plot_convoy.py");
  const std::string cmd = "/usr/bin/python3 '" + script.string() + "' '" + dir.string() + "'";
  if (std::system(cmd.c_str()) != 0) {
    std::fprintf(stderr, "%s: plotting failed (CSV files are in %s)\n", tool.c_str(),
                 dir.string().c_str());
    return false;
  }
  return true;
}

nlohmann::json json_number(double v) {
  return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json();
}

}  // namespace convoy::metrics
