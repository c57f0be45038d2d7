#pragma once
// The fleet port on DDS: one writer and one reader per fleet topic on the fleet-domain
// participant, every entity from its QoS profile. publish() converts and writes; take_inbox()
// takes everything the readers hold (own samples skipped). Trajectory points whose write fails
// (a full KEEP_ALL history) are kept and retried on the next publish/take, so none is lost.
// Vehicles whose participant goes away (it left, or its lease lapsed), whose node-report
// writer loses liveliness (only a profile with a topic lease has that; ours have none), or
// whose reports come from a new writer (the process restarted under its name), are reported
// by take_lost_peers().

#include <cstdint>
#include <deque>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include <fastdds/dds/core/condition/WaitSet.hpp>

#include "convoy/dds/participant.h"
#include "convoy/fleet/fleet_port.h"

namespace convoy::dds {

struct FleetPortCounters {
  std::uint64_t published = 0;
  std::uint64_t published_bytes = 0;  ///< serialized payload (CDR), without RTPS headers
  std::uint64_t received = 0;
  /// Writes that failed (history full, say): points are retried, other samples are dropped.
  std::uint64_t write_failures = 0;
  /// Samples with an enum value this build does not know (a newer peer, or garbage): dropped.
  std::uint64_t unknown_kind = 0;
  /// Secured: samples whose writer's certificate may not have written them (a vehicle keying
  /// a sample with another's name, a waypoint task not from a ground station): dropped.
  std::uint64_t forged = 0;
  std::map<std::string, std::uint64_t> published_by_kind;
};

/// What an endpoint listens to and writes. A vehicle has no use for the others' convoy status
/// (only the ground station shows it), and every reader it does not have is traffic it is not
/// woken for; it never writes ground commands. The ground station writes only tasks and
/// ground commands. The writers are those the keystore's permissions grant the role
/// (scripts/make-keystore), so the same port runs secured. kObserver reads as the ground
/// station does and writes nothing (a status or log under an observer's certificate). kAll
/// has every reader and writer: tools and tests that speak for several roles, unsecured.
enum class FleetEndpoint { kVehicle, kGroundStation, kObserver, kAll };

class DdsFleetPort : public fleet::FleetPort {
 public:
  /// `self` names this endpoint (a vehicle, or "gs"); `participant` must outlive the port.
  /// publish() of a kind the endpoint has no writer for throws DdsError.
  DdsFleetPort(Participant& participant, std::string self,
               FleetEndpoint endpoint = FleetEndpoint::kAll);
  ~DdsFleetPort() override;

  void publish(const fleet::FleetMessage& message) override;
  std::vector<fleet::FleetMessage> take_inbox() override;
  std::vector<std::string> take_lost_peers() override;

  /// Waits (wall time) until some fleet sample is available or the timeout passes.
  void wait_for_data(double timeout_s);

  /// Waits (wall time) until the reliable writers' samples are acknowledged, or timeout.
  void wait_for_acknowledgments(double timeout_s);

  FleetPortCounters counters() const;
  /// Readers matched by this port's trajectory-point writer (for tests and start-up checks).
  int matched_point_readers() const;

 private:
  class NodeReportListener;
  void flush_points();

  Participant& participant_;
  std::string self_;
  fdds::DataWriter* point_w_ = nullptr;
  fdds::DataWriter* error_w_ = nullptr;
  fdds::DataWriter* report_w_ = nullptr;
  fdds::DataWriter* task_w_ = nullptr;
  fdds::DataWriter* bid_w_ = nullptr;
  fdds::DataWriter* status_w_ = nullptr;
  fdds::DataWriter* command_w_ = nullptr;
  fdds::DataReader* point_r_ = nullptr;
  fdds::DataReader* error_r_ = nullptr;
  fdds::DataReader* report_r_ = nullptr;
  fdds::DataReader* task_r_ = nullptr;
  fdds::DataReader* bid_r_ = nullptr;
  fdds::DataReader* status_r_ = nullptr;
  fdds::DataReader* command_r_ = nullptr;
  std::unique_ptr<NodeReportListener> report_listener_;
  fdds::WaitSet waitset_;
  std::deque<fleet::TrajectoryPoint> pending_points_;
  mutable std::mutex mutex_;  ///< guards counters_ and the listener's lost list
  FleetPortCounters counters_;
};

}  // namespace convoy::dds
