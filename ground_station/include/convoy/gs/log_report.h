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

/// The convoy's order over time from the vehicles' statuses, for the metrics: once the task's
/// whole `chain` has formed, every order that lasts at least `min_lasting_s` and differs from
/// the one before is a change (indices into chain; a vehicle outside the chain is never in
/// it). An order is read from the newest status of each vehicle heard within `stale_s`: from
/// the leader that most followers chain to, each next vehicle is the follower whose target is
/// the one before. `statuses` in stamp order.
std::vector<metrics::OrderChange> order_changes(const std::vector<fleet::ConvoyStatus>& statuses,
                                                const std::vector<std::string>& chain,
                                                double min_lasting_s = 2.0, double stale_s = 5.0);

/// Throws std::runtime_error when the log holds no node report. The metrics follow the convoy
/// through re-formations (order_changes).
metrics::RunResult report_from_log(const FleetLog& log, const ReportOptions& options = {});

}  // namespace convoy::gs
