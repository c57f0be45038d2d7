#pragma once
// Runs a sweep's cells with the deterministic runner, on several threads. A cell's figures
// depend only on the cell (its own seed, its own agents and hulls), never on the thread or
// the order the cells ran in.

#include <cstddef>
#include <functional>
#include <vector>

#include "convoy/mission/mission_config.h"
#include "convoy/sweep/sweep_matrix.h"
#include "convoy/sweep/sweep_summary.h"

namespace convoy::sweep {

/// One cell over `base` (the matrix's mission): its circuit, fleet size, seed, wind and
/// policy, every vehicle placed afresh from the seed (MissionOptions::random_starts). A run
/// that throws gives a result with `error` set.
CellResult run_cell(const Matrix& m, const mission::MissionConfig& base, const Cell& cell);

/// Every cell on `jobs` threads (>= 1); results in the cells' order. `progress(done, total)`
/// is called from the worker threads, one call at a time, after each cell.
std::vector<CellResult> run_cells(const Matrix& m, const mission::MissionConfig& base,
                                  const std::vector<Cell>& cells, int jobs,
                                  const std::function<void(std::size_t, std::size_t)>& progress);

}  // namespace convoy::sweep
