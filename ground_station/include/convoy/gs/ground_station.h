#pragma once
// The ground station's DDS node: one fleet-domain participant with the fleet port (as "gs")
// and the sim clock. Every time it stamps is sim time from the clock.

#include <functional>
#include <memory>
#include <set>
#include <string>

#include "convoy/dds/dds_fleet_port.h"
#include "convoy/dds/discovery_tracker.h"
#include "convoy/dds/network_emulation.h"
#include "convoy/dds/vehicle_bus.h"
#include "convoy/fleet/messages.h"
#include "convoy/fleet/sanitize.h"

namespace convoy::gs {

class GroundStation {
 public:
  /// `writes`: false for a node that only listens (status, log), which then needs no permission
  /// to write tasks or ground commands under --secure (an observer's certificate).
  explicit GroundStation(const dds::DdsOptions& options, bool writes = true);

  /// Sim time now; waits up to timeout_s of wall time for the first clock sample and throws
  /// std::runtime_error when none comes (no sim server on this domain).
  double now_s(double timeout_s = 10.0);
  /// Takes every fleet sample waiting, waiting up to timeout_s of wall time for one. Samples
  /// that fail the agents' sanitising (NaN, inf, out of range, bad names) are dropped and
  /// counted, never shown, logged or reported.
  std::vector<fleet::FleetMessage> poll(double timeout_s);
  const fleet::RejectCounters& rejected() const { return rejected_; }
  /// Every remote participant on the fleet domain now, by the name it gives itself.
  std::multiset<std::string> peers() const { return discovery_->participant_names(); }
  /// The fleet port's counters (dds_fleet_port.h), e.g. forged samples dropped under --secure.
  dds::FleetPortCounters port_counters() const { return port_.counters(); }
  void publish(const fleet::FleetMessage& message) { port_.publish(message); }
  /// Waits (wall time) until every matched reader acknowledged what was published, or timeout.
  void flush(double timeout_s);
  int fleet_domain() const { return options_.fleet_domain(); }
  /// Vehicles (fleet participants "agent_<name>") whose task reader this node has discovered,
  /// so that a task it posts now reaches them.
  std::set<std::string> vehicles_reading_tasks() const;
  /// Vehicles whose ground-command reader this node has discovered.
  std::set<std::string> vehicles_reading_commands() const;
  /// The sim server's time warp, from its clock (1 until a clock sample arrived).
  double warp() const { return clock_->warp(); }
  /// The in-process network emulation of this node (--network-scenario), or null.
  const dds::NetworkEmulation* network() const { return network_.get(); }

 private:
  dds::DdsOptions options_;
  dds::QosLibrary qos_;
  std::unique_ptr<dds::DiscoveryTracker> discovery_;  // before the participant that calls it
  std::unique_ptr<dds::NetworkEmulation> network_;    // likewise
  std::unique_ptr<dds::Participant> participant_;
  std::unique_ptr<dds::DdsFleetPort> port_ptr_;
  dds::DdsFleetPort& port_;
  std::unique_ptr<dds::ClockReader> clock_;
  fleet::RejectCounters rejected_;
};

}  // namespace convoy::gs
