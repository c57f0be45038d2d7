#pragma once
// How a convoy run is reported, the same way by every tool that measures one (convoy_bench on
// the in-memory bus, convoy_gs report on a DDS fleet log): Table I of the paper as text, one
// JSON object per run, CSV time series and the Fig. 7/8 plots.

#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

#include "convoy/metrics/run_result.h"

namespace convoy::metrics {

/// "ConvoyPD w/ PSC" and so on, as the paper names the policies.
const char* policy_title(behaviours::Policy policy);

/// One run as the JSON object of convoy_bench --json's "runs" array. Non-finite indices are
/// null (JSON numbers must be finite).
nlohmann::json run_to_json(const RunResult& run);

/// v as a JSON number, or null when it is not finite (JSON has no inf or nan).
nlohmann::json json_number(double v);

/// WindowPeaks as JSON: {"from_s", "max_abs_range_error_m": [...], "string_stability_ratio":
/// [...]}, follower k at index k-1 (an infinite ratio is null).
nlohmann::json window_peaks_to_json(const WindowPeaks& peaks);

/// WindowPeaks as two lines on stdout, with the worst ratio and where it is.
void print_window_peaks(const WindowPeaks& peaks);

/// Table I for one run, on stdout.
void print_run_table(const RunResult& run);

/// tracks_<policy>.csv and range_error_<policy>.csv in dir (which must exist).
void write_run_csv(const std::filesystem::path& dir, const RunResult& run);

/// Draws the Fig. 7/8 PNGs from the CSV files in dir with scripts/plot_convoy.py (a data file:
/// convoy/common/data_files.h). Returns false
/// (after a one-line message on stderr naming `tool`) when plotting fails.
bool plot_runs(const std::filesystem::path& dir, const std::string& tool);

}  // namespace convoy::metrics
