#pragma once
// A sweep's summary as Markdown (docs-ready tables) and as JSON (every cell's figures too).

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "convoy/sweep/sweep_matrix.h"
#include "convoy/sweep/sweep_summary.h"

namespace convoy::sweep {

/// {"matrix": {...}, "summary": [per policy], "cells": [per cell, with "rerun"]}.
nlohmann::json report_json(const Matrix& m, const std::vector<CellResult>& results,
                           const std::vector<PolicySummary>& summaries);

/// The matrix, one row per policy (spread of PTIC(all), I_s, I_t; collisions; near misses;
/// minimum separation), the separation histogram, a circuit x fleet-size breakdown and the
/// worst cells with the command that re-runs each.
std::string report_markdown(const Matrix& m, const std::vector<CellResult>& results,
                            const std::vector<PolicySummary>& summaries);

}  // namespace convoy::sweep
