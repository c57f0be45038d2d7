#include "convoy/gs/ground_station.h"

#include <stdexcept>

#include "convoy/dds/topics.h"

namespace convoy::gs {

namespace {

std::vector<std::string> gs_roles() {
  return {dds::kRoleTrajectoryPoint,
          dds::kRoleNeighbourError,
          dds::kRoleNodeReport,
          dds::kRoleTask,
          dds::kRoleBid,
          dds::kRoleConvoyStatus,
          dds::kRoleGroundCommand,
          dds::kRoleSimClock};
}

std::set<std::string> vehicles_reading(const dds::DiscoveryTracker& discovery,
                                       const std::string& topic) {
  std::set<std::string> out;
  const std::string prefix = "agent_";
  for (const std::string& name : discovery.participants_reading(topic)) {
    if (name.rfind(prefix, 0) == 0) out.insert(name.substr(prefix.size()));
  }
  return out;
}

}  // namespace

GroundStation::GroundStation(const dds::DdsOptions& options, bool writes)
    : options_(options),
      qos_(dds::QosLibrary::load(options, gs_roles())),
      discovery_(std::make_unique<dds::DiscoveryTracker>()),
      network_(dds::NetworkEmulation::from_options(options, network::kGroundStationHost)),
      participant_(std::make_unique<dds::Participant>(qos_, options.fleet_domain(), "convoy_gs",
                                                      discovery_.get(), network_.get())),
      port_ptr_(std::make_unique<dds::DdsFleetPort>(
          *participant_, "gs",
          writes ? dds::FleetEndpoint::kGroundStation : dds::FleetEndpoint::kObserver)),
      port_(*port_ptr_),
      clock_(std::make_unique<dds::ClockReader>(*participant_)) {}

std::set<std::string> GroundStation::vehicles_reading_tasks() const {
  return vehicles_reading(*discovery_, dds::kTaskTopic);
}

std::set<std::string> GroundStation::vehicles_reading_commands() const {
  return vehicles_reading(*discovery_, dds::kGroundCommandTopic);
}

double GroundStation::now_s(double timeout_s) {
  const auto t = clock_->now_s(timeout_s);
  if (t && network_) network_->set_clock(*t, clock_->warp());
  if (!t) {
    throw std::runtime_error("no sim clock on fleet domain " +
                             std::to_string(options_.fleet_domain()) +
                             " (is sim_server running with the same --domain?)");
  }
  return *t;
}

std::vector<fleet::FleetMessage> GroundStation::poll(double timeout_s) {
  auto inbox = port_.take_inbox();
  if (inbox.empty()) {
    port_.wait_for_data(timeout_s);
    inbox = port_.take_inbox();
  }
  std::vector<fleet::FleetMessage> clean;
  clean.reserve(inbox.size());
  for (auto& m : inbox) {
    if (fleet::sanitize(m, rejected_)) clean.push_back(std::move(m));
  }
  return clean;
}

void GroundStation::flush(double timeout_s) {
  port_.wait_for_acknowledgments(timeout_s);
}

}  // namespace convoy::gs
