#include "convoy/dds/writer_identity.h"

#include <type_traits>

#include "convoy/fleet/sanitize.h"

namespace convoy::dds {

namespace rtps = eprosima::fastrtps::rtps;
namespace fdds = eprosima::fastdds::dds;

namespace {

constexpr const char* kVehicleRole = "vehicle";
constexpr const char* kGroundStationRole = "ground_station";

bool valid_role(const std::string& role) {
  return role == kVehicleRole || role == kGroundStationRole || role == "sim_server" ||
         role == "observer";
}

}  // namespace

std::optional<WriterIdentity> identity_from_subject(std::string_view subject) {
  WriterIdentity id;
  std::size_t pos = 0;
  while (pos < subject.size()) {
    if (subject[pos] != '/') return std::nullopt;
    const std::size_t end = std::min(subject.find('/', pos + 1), subject.size());
    const std::string_view field = subject.substr(pos + 1, end - pos - 1);
    const std::size_t eq = field.find('=');
    if (eq == std::string_view::npos) return std::nullopt;
    const std::string_view key = field.substr(0, eq);
    const std::string value(field.substr(eq + 1));
    if (key == "CN") id.name = value;
    if (key == "OU") id.role = value;
    pos = end;
  }
  if (!fleet::valid_vehicle_name(id.name) || !valid_role(id.role)) return std::nullopt;
  return id;
}

bool may_write(const WriterIdentity& who, const fleet::FleetMessage& message) {
  const bool vehicle = who.role == kVehicleRole;
  const bool ground = who.role == kGroundStationRole;
  return std::visit(
      [&](const auto& m) {
        using T = std::decay_t<decltype(m)>;
        if constexpr (std::is_same_v<T, fleet::TrajectoryPoint>) {
          return vehicle && m.sender == who.name;
        } else if constexpr (std::is_same_v<T, fleet::Bid>) {
          return vehicle && m.bidder == who.name;
        } else if constexpr (std::is_same_v<T, fleet::Task>) {
          if (m.kind == fleet::TaskKind::kWaypoint) return ground;
          return vehicle && m.issuer == who.name;
        } else if constexpr (std::is_same_v<T, fleet::GroundCommand>) {
          return ground;
        } else {  // NeighbourError, NodeReport, ConvoyStatus: keyed by `vehicle`
          return vehicle && m.vehicle == who.name;
        }
      },
      message);
}

std::optional<WriterIdentity> IdentityRegistry::find(const rtps::GuidPrefix_t& prefix) const {
  std::lock_guard<std::mutex> lock(mutex_);
  const auto it = identities_.find(prefix);
  if (it == identities_.end()) return std::nullopt;
  return it->second;
}

void IdentityRegistry::on_participant_discovery(fdds::DomainParticipant* participant,
                                                rtps::ParticipantDiscoveryInfo&& info) {
  using Status = rtps::ParticipantDiscoveryInfo;
  if (info.status == Status::DISCOVERED_PARTICIPANT ||
      info.status == Status::CHANGED_QOS_PARTICIPANT) {
    std::optional<WriterIdentity> id;
    for (const auto& p : info.info.identity_token_.properties()) {
      if (p.name() == "dds.cert.sn") id = identity_from_subject(p.value());
    }
    std::lock_guard<std::mutex> lock(mutex_);
    if (id) {
      identities_[info.info.m_guid.guidPrefix] = *id;
    } else {
      identities_.erase(info.info.m_guid.guidPrefix);
    }
  }
  ForwardingListener::on_participant_discovery(participant, std::move(info));
}

}  // namespace convoy::dds
