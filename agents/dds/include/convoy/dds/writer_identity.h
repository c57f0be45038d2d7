#pragma once
// Who wrote a sample, under DDS-Security. Access control says which identity may write which
// topic, but trajectory points, neighbour errors, node reports, bids and statuses are written
// by every vehicle, each keyed by its own name: that a vehicle writes only under its own name
// is checked here, against the identity its certificate proves.
//
// The certificate's subject names the process and its role (scripts/make-keystore:
// "/O=convoy/OU=<role>/CN=<name>"). A participant announces it in its identity token
// ("dds.cert.sn"), the PKI-DH handshake refuses a peer whose certificate has another subject,
// and the first 47 bits of its GUID are derived from that subject: a writer's GUID prefix,
// once authenticated, stands for its subject.

#include <map>
#include <mutex>
#include <optional>
#include <string>
#include <string_view>

#include <fastdds/rtps/common/GuidPrefix_t.hpp>

#include "convoy/dds/forwarding_listener.h"

#include "convoy/fleet/messages.h"

namespace convoy::dds {

struct WriterIdentity {
  std::string name;  ///< CN: a vehicle's name, "sim_server", "ground_station", ...
  std::string role;  ///< OU: vehicle, sim_server, ground_station or observer
};

/// The identity in an OpenSSL one-line subject ("/O=convoy/OU=vehicle/CN=abe"); none when the
/// subject has no CN or OU, or they are not valid names (from the network: never trusted).
std::optional<WriterIdentity> identity_from_subject(std::string_view subject);

/// Whether `who` may have written `message`: a vehicle-keyed kind only by the vehicle of that
/// name, a convoy task only by its issuing vehicle, a waypoint task and a ground command only
/// by a ground station (pure).
bool may_write(const WriterIdentity& who, const fleet::FleetMessage& message);

/// Learns each remote participant's identity from discovery and forwards every callback to
/// `next` (may be null). Thread-safe: Fast DDS calls it from its own threads.
class IdentityRegistry final : public ForwardingListener {
 public:
  using ForwardingListener::ForwardingListener;

  /// The identity of the participant with this GUID prefix; none if unknown.
  std::optional<WriterIdentity> find(const eprosima::fastrtps::rtps::GuidPrefix_t& prefix) const;

  void on_participant_discovery(eprosima::fastdds::dds::DomainParticipant* participant,
                                eprosima::fastrtps::rtps::ParticipantDiscoveryInfo&& info) override;

 private:
  mutable std::mutex mutex_;
  std::map<eprosima::fastrtps::rtps::GuidPrefix_t, WriterIdentity> identities_;
};

}  // namespace convoy::dds
