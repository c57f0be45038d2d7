#pragma once
// Every vehicle's decisions of a run as CSV (convoy_bench --out): for tuning and for finding
// out why a vehicle did what it did.

#include <filesystem>

#include "convoy/runner/convoy_run.h"

namespace convoy::runner {

/// decisions_<policy>.csv in dir (which must exist): one row per DecisionSample, time order.
/// Nothing when the run recorded no decisions.
void write_decisions_csv(const std::filesystem::path& dir, const RunResult& run);

}  // namespace convoy::runner
