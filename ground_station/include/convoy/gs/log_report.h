#pragma once
// The convoy metrics of a DDS run, from the ground station's fleet log: the same RunResult
// (and so the same table, JSON and plots) as convoy_bench. Pure code.
//
// The run covers the waypoint task's posting (without one in the log: the first node report)
// to the leader's route completion (its status
// says route_complete; without one, the last node report). The convoy order is the
// longest chain carried by a convoy task. Each vehicle's track is its node reports, resampled
// on a common grid of sample_period_s (linear; headings along the shorter arc), since the
// metrics need every track sampled at the same times.

#include <string>

#include "convoy/gs/fleet_log.h"
#include "convoy/metrics/run_result.h"

namespace convoy::gs {

struct ReportOptions {
  double sample_period_s = 0.5;
};

/// Throws std::runtime_error when the log holds no node report.
metrics::RunResult report_from_log(const FleetLog& log, const ReportOptions& options = {});

}  // namespace convoy::gs
