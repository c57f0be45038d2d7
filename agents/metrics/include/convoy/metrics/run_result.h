#pragma once
// What one convoy run measured, however it was run (convoy_bench's in-memory runner, or a DDS
// fleet's log read by convoy_gs report): the policy, the chain the auctions formed, the
// paper's metrics and every vehicle's track.

#include <cstdint>
#include <string>
#include <vector>

#include "convoy/behaviours/params.h"
#include "convoy/fleet/memory_bus.h"
#include "convoy/metrics/convoy_metrics.h"

namespace convoy::metrics {

struct RunResult {
  behaviours::Policy policy = behaviours::Policy::kPdPsc;
  int agents = 0;
  std::uint64_t seed = 0;
  double ideal_range_m = 0.0;
  bool convoy_formed = false;  ///< every vehicle in one chain, all agreeing on it
  std::vector<std::string> chain;
  ConvoyMetrics metrics;
  std::vector<VehicleTrack> tracks;  ///< in chain order (unplaced vehicles last)
  double sim_seconds = 0.0;
  double wall_seconds = 0.0;
  fleet::BusCounters bus;  ///< in-memory runs only
  std::uint64_t rejected_samples = 0;
};

}  // namespace convoy::metrics
