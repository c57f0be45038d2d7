#include "convoy/sweep/sweep_run.h"

#include <algorithm>
#include <atomic>
#include <exception>
#include <mutex>
#include <thread>

#include "convoy/runner/convoy_run.h"

namespace convoy::sweep {

CellResult run_cell(const Matrix& m, const mission::MissionConfig& base, const Cell& cell) {
  CellResult out;
  out.cell = cell;
  try {
    runner::RunOptions options;
    options.policy = cell.policy;
    options.agents = cell.agents;
    options.seed = cell.seed;
    options.wind_mps = cell.wind_mps;
    const Circuit& circuit = m.circuits.at(cell.circuit);
    if (!circuit.points.empty()) options.waypoints = circuit.points;
    options.random_starts = true;
    const runner::RunResult r = runner::run_convoy(base, options);
    out.formed = r.convoy_formed;
    out.ptic_all = r.metrics.all_ptic;
    out.I_s = r.metrics.all_I_s;
    out.I_t = r.metrics.all_I_t;
    out.collisions = r.metrics.collisions;
    out.min_separation_m = r.metrics.min_separation_m;
    out.min_separation_t_s = r.metrics.min_separation_t_s;
    out.closest_pair = r.metrics.closest_a + "-" + r.metrics.closest_b;
    out.max_string_ratio = 1.0;
    out.max_formed_string_ratio = 1.0;
    for (const auto& f : r.metrics.followers) {
      if (f.k < 2) continue;
      out.max_string_ratio = std::max(out.max_string_ratio, f.string_stability_ratio);
      out.max_formed_string_ratio =
          std::max(out.max_formed_string_ratio, f.formed_string_stability_ratio);
    }
    out.wall_s = r.wall_seconds;
  } catch (const std::exception& e) {
    out.error = e.what();
  }
  return out;
}

std::vector<CellResult> run_cells(const Matrix& m, const mission::MissionConfig& base,
                                  const std::vector<Cell>& cells, int jobs,
                                  const std::function<void(std::size_t, std::size_t)>& progress) {
  std::vector<CellResult> results(cells.size());
  std::atomic<std::size_t> next{0};
  std::size_t done = 0;
  std::mutex progress_mutex;
  const auto work = [&] {
    for (std::size_t i = next++; i < cells.size(); i = next++) {
      results[i] = run_cell(m, base, cells[i]);
      const std::lock_guard<std::mutex> lock(progress_mutex);
      ++done;
      if (progress) progress(done, cells.size());
    }
  };
  const auto threads = static_cast<std::size_t>(std::clamp(jobs, 1, 256));
  std::vector<std::thread> pool;
  for (std::size_t t = 1; t < std::min(threads, cells.size()); ++t) pool.emplace_back(work);
  work();
  for (std::thread& t : pool) t.join();
  return results;
}

}  // namespace convoy::sweep
