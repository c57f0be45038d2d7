// convoy_bench: the deterministic runner. A whole convoy mission in one process on a virtual
// clock, for each policy asked; prints Table I of the paper (or one JSON object with --json)
// and, with --out, writes CSV time series (tracks, range errors, every vehicle's decisions)
// and plots.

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

#include "convoy/common/data_files.h"
#include "convoy/metrics/run_report.h"
#include "convoy/mission/mission_loader.h"
#include "convoy/network/scenario_loader.h"
#include "convoy/runner/convoy_run.h"
#include "convoy/runner/decisions_csv.h"

namespace {

using convoy::behaviours::Policy;
using convoy::runner::RunResult;

std::vector<Policy> policies_of(const std::string& name) {
  if (name == "all") return {Policy::kBaseline, Policy::kPd, Policy::kPdPsc};
  return {convoy::behaviours::policy_from_string(name, "--policy")};
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Deterministic convoy runner: a whole mission in one process on a virtual clock"};
  std::string mission_path = convoy::find_data_file("missions/stress_circuit.pbtxt");
  std::string policy = "all";
  int agents = 0;
  std::string waypoints;
  int laps = 0;
  long long seed = -1;
  double loss = -1.0, latency = -1.0, wind = -1.0;
  bool json = false, progress = false, schema = false, random_starts = false;
  std::string out_dir;
  std::vector<std::string> commands;
  std::vector<std::string> kills;
  std::string scenario_path;
  double peaks_from = -1.0;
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
  app.add_flag("--random-starts", random_starts,
               "place every vehicle afresh from the seed in a start cluster sized for the fleet "
               "(as convoy_sweep does)");
  app.add_option("--command", commands,
                 "ground command KIND@T[:VEHICLE] (halt, resume, return at sim second T, to one "
                 "vehicle or all); repeatable. The run then lasts the mission's duration");
  app.add_option("--kill", kills,
                 "VEHICLE@T: that vehicle's autonomy dies at sim second T (zero thrust, silent); "
                 "repeatable");
  app.add_option("--scenario", scenario_path,
                 "network scenario (missions/network/*.pbtxt) applied to the in-memory bus; "
                 "prints how long the convoy took to come back after each cut");
  app.add_option("--peaks-from", peaks_from,
                 "also print each follower's max |r_e| and the string stability ratio from sim "
                 "second S on (how a disturbance then spreads, e.g. after --command halt@S:LEADER)")
      ->check(CLI::Range(0.0, 1e9));
  app.add_flag("--json", json, "print one JSON object on stdout instead of tables");
  app.add_option("--out", out_dir,
                 "directory for CSV time series (tracks, range errors, every vehicle's "
                 "decisions) and plots");
  app.add_flag("--progress", progress, "progress bar on stderr");
  app.add_flag("--schema", schema,
               "print every mission-file parameter (field, what it sets, type, default, rule, "
               "policies that use it) and exit");
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::fprintf(stderr, "%s: %s\n", "convoy_bench", e.what());  // one line, not CLI11's two
    return 2;
  }

  if (schema) {
    std::printf("%-44s %-40s %-7s %-10s %-16s %s\n", "field", "sets", "type", "default", "rule",
                "used by");
    for (const auto& f : convoy::mission::mission_schema()) {
      std::string keys;
      for (const auto& k : f.keys) keys += (keys.empty() ? "" : " ") + k;
      std::printf("%-44s %-40s %-7s %-10s %-16s %s\n", f.field.c_str(), keys.c_str(),
                  f.type.c_str(), f.default_value.c_str(), f.rule.empty() ? "-" : f.rule.c_str(),
                  f.used_by.empty() ? "all" : f.used_by.c_str());
    }
    return 0;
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
    options.random_starts = random_starts;
    for (const std::string& c : commands) {
      options.commands.push_back(convoy::runner::parse_scheduled_command(c, "--command"));
    }
    for (const std::string& k : kills) {
      options.failures.push_back(convoy::runner::parse_scheduled_failure(k, "--kill"));
    }
    if (!scenario_path.empty()) options.network = convoy::network::load_scenario(scenario_path);
    options.run_full_duration = !options.commands.empty();
    if (!out_dir.empty()) std::filesystem::create_directories(out_dir);
    options.record_decisions = !out_dir.empty();

    nlohmann::json runs = nlohmann::json::array();
    for (Policy p : policies_of(policy)) {
      options.policy = p;
      convoy::mission::MissionConfig run_mission = mission;
      run_mission.policy = p;
      for (const std::string& w : convoy::mission::ignored_field_warnings(run_mission)) {
        std::fprintf(stderr, "%s\n", w.c_str());
      }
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
      nlohmann::json rejoins = nlohmann::json::array();
      for (const convoy::runner::Rejoin& j : r.rejoins) {
        rejoins.push_back({{"heal_s", j.heal_s},
                           {"back_after_s", j.back_after_s ? nlohmann::json(*j.back_after_s)
                                                           : nlohmann::json(nullptr)}});
      }
      if (json) {
        nlohmann::json run = convoy::metrics::run_to_json(r);
        if (options.network) run["rejoins"] = rejoins;
        if (peaks_from >= 0.0) {
          run["peaks_from"] = convoy::metrics::window_peaks_to_json(
              convoy::metrics::range_error_peaks_from(r.metrics, peaks_from));
        }
        runs.push_back(std::move(run));
      } else {
        convoy::metrics::print_run_table(r);
        if (peaks_from >= 0.0) {
          convoy::metrics::print_window_peaks(
              convoy::metrics::range_error_peaks_from(r.metrics, peaks_from));
        }
        for (const convoy::runner::Rejoin& j : r.rejoins) {
          if (j.back_after_s) {
            std::printf("heal at %.1f s: convoy back in range %.1f s later\n", j.heal_s,
                        *j.back_after_s);
          } else {
            std::printf("heal at %.1f s: convoy never back in range\n", j.heal_s);
          }
        }
      }
      if (!out_dir.empty()) {
        convoy::metrics::write_run_csv(out_dir, r);
        convoy::runner::write_decisions_csv(out_dir, r);
      }
    }
    if (json) std::cout << nlohmann::json{{"runs", runs}}.dump() << "\n";
    if (!out_dir.empty() && !convoy::metrics::plot_runs(out_dir, "convoy_bench")) return 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "convoy_bench: %s\n", e.what());
    return 1;
  }
  return 0;
}
