// convoy_sweep: runs a matrix of deterministic convoy runs (circuits x fleet sizes x seeds x
// wind x policies, missions/sweep/*.pbtxt) on every core and writes its summary as Markdown
// and JSON: the spread of PTIC(all), I_s and I_t per policy, collisions, near misses, the
// distribution of minimum separation and the worst cells, each with the command that re-runs it.

#include <unistd.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <string>
#include <thread>
#include <vector>

#include <fmt/core.h>

#include "convoy/common/data_files.h"
#include "convoy/mission/mission_loader.h"
#include "convoy/sweep/sweep_loader.h"
#include "convoy/sweep/sweep_report.h"
#include "convoy/sweep/sweep_run.h"

namespace {

void write_file(const std::filesystem::path& path, const std::string& text) {
  std::ofstream f(path);
  f << text;
  if (!f) throw std::runtime_error(path.string() + ": cannot write");
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Convoy sweep: a matrix of deterministic runs on every core, summarised"};
  std::string matrix_path = convoy::find_data_file("missions/sweep/calm.pbtxt");
  int jobs = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  std::string out_dir;
  std::vector<std::string> circuits;
  std::vector<int> agents;
  std::vector<std::string> policies;
  int seed_first = -1, seed_count = 0;
  bool no_progress = false;
  app.add_option("--matrix", matrix_path, "sweep matrix file (missions/sweep/*.pbtxt)")
      ->capture_default_str();
  app.add_option("--jobs", jobs, "runs at once")->check(CLI::Range(1, 256))->capture_default_str();
  app.add_option("--out", out_dir,
                 "directory for summary.md and summary.json (default: "
                 "out/sweep/<matrix name>)");
  app.add_option("--circuits", circuits, "only these circuits of the matrix");
  app.add_option("--agents", agents, "fleet sizes instead of the matrix's")
      ->check(CLI::Range(2, 200));
  app.add_option("--seed-first", seed_first, "first seed instead of the matrix's")
      ->check(CLI::Range(0, 1 << 30));
  app.add_option("--seeds", seed_count, "number of seeds instead of the matrix's")
      ->check(CLI::Range(1, 10000));
  app.add_option("--policy", policies, "policies instead of the matrix's (baseline, pd, pd_psc)")
      ->check(CLI::IsMember({"baseline", "pd", "pd_psc"}));
  app.add_flag("--no-progress", no_progress, "no progress bar on stderr");
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::fprintf(stderr, "convoy_sweep: %s\n", e.what());
    return 2;
  }

  try {
    convoy::sweep::Matrix m = convoy::sweep::load_matrix(matrix_path);
    if (!circuits.empty()) {
      std::vector<convoy::sweep::Circuit> kept;
      for (const std::string& name : circuits) {
        const auto it =
            std::find_if(m.circuits.begin(), m.circuits.end(),
                         [&](const convoy::sweep::Circuit& c) { return c.name == name; });
        if (it == m.circuits.end()) {
          throw convoy::ConfigError("--circuits = \"" + name + "\": not a circuit of " +
                                    matrix_path);
        }
        kept.push_back(*it);
      }
      m.circuits = kept;
    }
    if (!agents.empty()) m.agents = agents;
    if (seed_first >= 0) m.seed_first = static_cast<std::uint64_t>(seed_first);
    if (seed_count > 0) m.seed_count = seed_count;
    if (!policies.empty()) {
      m.policies.clear();
      for (const std::string& p : policies) {
        m.policies.push_back(convoy::behaviours::policy_from_string(p, "--policy"));
      }
    }
    m.validate();
    const convoy::mission::MissionConfig base =
        convoy::mission::load_mission(convoy::find_data_file(m.mission_path));
    const std::vector<convoy::sweep::Cell> cells = convoy::sweep::expand(m);

    const bool bar = !no_progress && isatty(STDERR_FILENO) != 0;
    const auto start = std::chrono::steady_clock::now();
    const auto progress = [&](std::size_t done, std::size_t total) {
      const double elapsed =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      if (bar) {
        const int width = 40;
        const auto filled = static_cast<std::size_t>(width * done / total);
        std::fprintf(stderr, "\r[%s%s] %zu/%zu cells, %.0f s", std::string(filled, '#').c_str(),
                     std::string(width - filled, '.').c_str(), done, total, elapsed);
        if (done == total) std::fprintf(stderr, "\n");
      } else if (done == total || done % 50 == 0) {
        std::fprintf(stderr, "convoy_sweep: %zu/%zu cells, %.0f s\n", done, total, elapsed);
      }
    };
    const std::vector<convoy::sweep::CellResult> results =
        convoy::sweep::run_cells(m, base, cells, jobs, progress);
    const auto summaries = convoy::sweep::summarize(results);

    const std::filesystem::path dir =
        out_dir.empty() ? std::filesystem::path("out/sweep") / (m.name.empty() ? "sweep" : m.name)
                        : std::filesystem::path(out_dir);
    std::filesystem::create_directories(dir);
    const std::string md = convoy::sweep::report_markdown(m, results, summaries);
    write_file(dir / "summary.md", md);
    write_file(dir / "summary.json",
               convoy::sweep::report_json(m, results, summaries).dump(1) + "\n");
    std::cout << md;
    std::fprintf(stderr, "convoy_sweep: wrote %s and %s\n", (dir / "summary.md").c_str(),
                 (dir / "summary.json").c_str());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "convoy_sweep: %s\n", e.what());
    return 1;
  }
  return 0;
}
