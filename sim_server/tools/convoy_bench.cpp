// convoy_bench: the deterministic runner. A whole convoy mission in one process on a virtual
// clock, for each policy asked; prints Table I of the paper (or one JSON object with --json)
// and, with --out, writes CSV time series and plots.

#include <CLI/CLI.hpp>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <iostream>
#include <string>
#include <vector>

#include <fmt/core.h>
#include <fmt/os.h>
#include <nlohmann/json.hpp>

#include "convoy/mission/mission_loader.h"
#include "convoy/runner/convoy_run.h"

namespace {

using convoy::behaviours::Policy;
using convoy::runner::RunResult;

const char* title(Policy p) {
  switch (p) {
    case Policy::kBaseline: return "ConvoyBaseline";
    case Policy::kPd: return "ConvoyPD";
    case Policy::kPdPsc: return "ConvoyPD w/ PSC";
  }
  return "?";
}

// JSON numbers must be finite; an index with a zero denominator is reported as null.
nlohmann::json number(double v) {
  return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json();
}

nlohmann::json to_json(const RunResult& r) {
  const auto& m = r.metrics;
  nlohmann::json per_agent = nlohmann::json::array();
  for (const auto& f : m.followers) {
    per_agent.push_back({{"k", f.k},
                         {"name", f.name},
                         {"I_s", number(f.I_s)},
                         {"I_t", number(f.I_t)},
                         {"ptic", number(f.ptic)},
                         {"mean_abs_range_error_m", number(f.mean_abs_range_error_m)},
                         {"max_abs_range_error_m", number(f.max_abs_range_error_m)},
                         {"mean_abs_speed_error_mps", number(f.mean_abs_speed_error_mps)},
                         {"string_stability_ratio", number(f.string_stability_ratio)}});
  }
  return {{"policy", convoy::behaviours::to_string(r.policy)},
          {"agents", r.agents},
          {"seed", r.seed},
          {"all",
           {{"I_s", number(m.all_I_s)}, {"I_t", number(m.all_I_t)}, {"ptic", number(m.all_ptic)}}},
          {"per_agent", per_agent},
          {"min_separation_m", number(m.min_separation_m)},
          {"collisions", m.collisions},
          {"convoy_formed", r.convoy_formed},
          {"chain", r.chain},
          {"sim_seconds", r.sim_seconds},
          {"wall_seconds", r.wall_seconds}};
}

std::string cell(double v, bool percent) {
  if (!std::isfinite(v)) return "-";
  return percent ? fmt::format("{:.0f}%", 100.0 * v) : fmt::format("{:.2f}", v);
}

void print_table(const RunResult& r) {
  const auto& m = r.metrics;
  std::string chain;
  for (const auto& n : r.chain) chain += (chain.empty() ? "" : " > ") + n;
  fmt::print("{} ({}), {} agents, seed {}, convoy formed by auction: {} [{}]\n", title(r.policy),
             convoy::behaviours::to_string(r.policy), r.agents, r.seed,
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
  fmt::print(
      "\nmin separation {:.2f} m, collisions (< 1 m) {}, {:.0f} sim s in {:.2f} wall s "
      "({:.0f}x real time)\n\n",
      m.min_separation_m, m.collisions, r.sim_seconds, r.wall_seconds,
      r.sim_seconds / std::max(r.wall_seconds, 1e-9));
}

void write_csv(const std::filesystem::path& dir, const RunResult& r) {
  const std::string policy = convoy::behaviours::to_string(r.policy);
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

std::vector<Policy> policies_of(const std::string& name) {
  if (name == "baseline") return {Policy::kBaseline};
  if (name == "pd") return {Policy::kPd};
  if (name == "pd_psc") return {Policy::kPdPsc};
  return {Policy::kBaseline, Policy::kPd, Policy::kPdPsc};
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Deterministic convoy runner: a whole mission in one process on a virtual clock"};
  std::string mission_path = "missions/stress_circuit.pbtxt";
  std::string policy = "all";
  int agents = 0;
  std::string waypoints;
  int laps = 0;
  long long seed = -1;
  double loss = -1.0, latency = -1.0, wind = -1.0;
  bool json = false, progress = false;
  std::string out_dir;
  app.add_option("--mission", mission_path, "mission file (protobuf text format)")
      ->capture_default_str();
  app.add_option("--policy", policy, "baseline, pd, pd_psc or all")
      ->capture_default_str()
      ->check(CLI::IsMember({"baseline", "pd", "pd_psc", "all"}));
  app.add_option("--agents", agents, "total vehicles (extras placed near the start area)")
      ->check(CLI::Range(2, 200));
  app.add_option("--waypoints", waypoints, "circuit as \"x,y:x,y:...\" (replaces the mission's)");
  app.add_option("--laps", laps, "laps of the circuit")->check(CLI::Range(1, 100));
  app.add_option("--seed", seed, "random seed (default: the mission's)")
      ->check(CLI::Range(0LL, 1LL << 62));
  app.add_option("--loss", loss, "fraction of fleet messages dropped, [0, 1)")
      ->check(CLI::Range(0.0, 0.99));
  app.add_option("--latency-s", latency, "fleet message latency, sim seconds")
      ->check(CLI::Range(0.0, 60.0));
  app.add_option("--wind-mps", wind, "mean wind speed (gusting)")->check(CLI::Range(0.0, 30.0));
  app.add_flag("--json", json, "print one JSON object on stdout instead of tables");
  app.add_option("--out", out_dir, "directory for CSV time series and plots");
  app.add_flag("--progress", progress, "progress bar on stderr");
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::fprintf(stderr, "%s: %s\n", "convoy_bench", e.what());  // one line, not CLI11's two
    return 2;
  }

  try {
    const convoy::mission::MissionConfig mission = convoy::mission::load_mission(mission_path);
    convoy::runner::RunOptions options;
    if (agents > 0) options.agents = agents;
    if (!waypoints.empty()) {
      options.waypoints = convoy::mission::parse_point_string(waypoints, "--waypoints");
    }
    if (laps > 0) options.laps = laps;
    if (seed >= 0) options.seed = static_cast<std::uint64_t>(seed);
    if (loss >= 0.0) options.loss = loss;
    if (latency >= 0.0) options.latency_s = latency;
    if (wind >= 0.0) options.wind_mps = wind;
    if (!out_dir.empty()) std::filesystem::create_directories(out_dir);

    nlohmann::json runs = nlohmann::json::array();
    for (Policy p : policies_of(policy)) {
      options.policy = p;
      if (progress) {
        const std::string label = convoy::behaviours::to_string(p);
        options.progress = [label](double f) {
          const int width = 40;
          const int filled = static_cast<int>(f * width);
          std::fprintf(stderr, "\r%-8s [%s%s] %3.0f%%", label.c_str(),
                       std::string(static_cast<std::size_t>(filled), '#').c_str(),
                       std::string(static_cast<std::size_t>(width - filled), '.').c_str(),
                       100.0 * f);
          if (f >= 1.0) std::fprintf(stderr, "\n");
        };
      }
      const RunResult r = convoy::runner::run_convoy(mission, options);
      if (json) {
        runs.push_back(to_json(r));
      } else {
        print_table(r);
      }
      if (!out_dir.empty()) write_csv(out_dir, r);
    }
    if (json) std::cout << nlohmann::json{{"runs", runs}}.dump() << "\n";
    if (!out_dir.empty()) {
      const std::filesystem::path script =
          std::filesystem::path(CONVOY_SOURCE_DIR) / "scripts" / "plot_convoy.py";
      const std::string cmd = "/usr/bin/python3 '" + script.string() + "' '" + out_dir + "'";
      if (std::system(cmd.c_str()) != 0) {
        std::fprintf(stderr, "convoy_bench: plotting failed (CSV files are in %s)\n",
                     out_dir.c_str());
        return 1;
      }
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "convoy_bench: %s\n", e.what());
    return 1;
  }
  return 0;
}
