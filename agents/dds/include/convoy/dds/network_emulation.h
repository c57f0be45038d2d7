#pragma once
// In-process network degradation of one host's fleet participant, driven by a network scenario
// (convoy/network/scenario.h): a Fast DDS transport decorator wraps the participant's UDP
// transports and judges every datagram by the scenario. Off unless --network-scenario (or
// $CONVOY_NETWORK_SCENARIO) is given; never installed on the vehicle bus.
//
// Where it acts: what this host receives is cut, lost, delayed or duplicated by the rules of
// the link sender -> this host (the sender is known from the RTPS header's GUID prefix and the
// "convoy.host" property every emulated participant announces in discovery; a sender not
// discovered yet counts as "any host"); what it sends is shaped by its caps (then sent from a
// socket of the decorator's own). Delays and caps run in sim-equivalent time: the executable
// feeds the sim clock with set_clock(), and a 300 ms delay lasts 30 ms of wall time at warp 10.
//
// Shared memory is refused: it would carry the data around the emulated network.

#include <map>
#include <memory>
#include <string>

#include <fastdds/dds/domain/DomainParticipantListener.hpp>
#include <fastdds/dds/domain/qos/DomainParticipantQos.hpp>
#include <fastdds/rtps/common/GuidPrefix_t.hpp>

#include "convoy/dds/dds_options.h"
#include "convoy/network/impairment.h"
#include "convoy/network/scenario.h"

namespace convoy::dds {

namespace detail {
struct EmulationState;
}

/// The property a participant announces its host name in.
inline constexpr const char* kHostProperty = "convoy.host";

/// What one host's emulated network has done so far (all links together).
struct EmulationCounters {
  std::uint64_t received = 0;  ///< datagrams that reached the decorator
  std::uint64_t received_bytes = 0;
  std::uint64_t cut = 0;
  std::uint64_t lost = 0;
  std::uint64_t delayed = 0;
  std::uint64_t duplicated = 0;
  std::uint64_t unknown_sender = 0;  ///< datagrams from a participant not discovered yet
  /// Every destination copy, but a participant announcement sent to many initial peers at once
  /// counts once: on a radio it is one broadcast (loopback has no multicast).
  std::uint64_t sent_datagrams = 0;
  std::uint64_t sent_bytes = 0;  ///< RTPS bytes, UDP/IP headers not included
  std::uint64_t shaped = 0;
  std::uint64_t cap_dropped = 0;
  std::uint64_t send_errors = 0;  ///< copies the decorator's own socket failed to send
};

class NetworkEmulation {
 public:
  /// The emulation of `host` if options name a scenario file, else nullptr. Throws ConfigError
  /// for a bad scenario file (file:line, key, value).
  static std::unique_ptr<NetworkEmulation> from_options(const DdsOptions& options,
                                                        const std::string& host);
  NetworkEmulation(network::Scenario scenario, std::string host);
  ~NetworkEmulation();
  NetworkEmulation(const NetworkEmulation&) = delete;
  NetworkEmulation& operator=(const NetworkEmulation&) = delete;

  /// Wraps the transports of `qos` and announces the host. Throws DdsError for a profile that
  /// uses shared memory or a transport other than UDPv4.
  void install(eprosima::fastdds::dds::DomainParticipantQos& qos) const;
  /// A listener that learns which GUID prefix is which host, then forwards every discovery
  /// callback to `next` (may be null). Owned by this object; install it at creation.
  eprosima::fastdds::dds::DomainParticipantListener* listener(
      eprosima::fastdds::dds::DomainParticipantListener* next);

  /// The participant's own GUID prefix (its own datagrams are never degraded).
  void learn_self(const eprosima::fastrtps::rtps::GuidPrefix_t& prefix);
  /// The sim clock as this process knows it (sim s, warp); thread-safe.
  void set_clock(double sim_s, double warp);

  const std::string& host() const;
  const network::Scenario& scenario() const;
  EmulationCounters counters() const;
  /// Per link sender -> this host ("" for senders not discovered yet).
  std::map<std::string, network::LinkCounters> link_counters() const;
  /// "net_received=... net_cut=..." for the executables' stats lines.
  std::string stats() const;

 private:
  class Listener;
  std::shared_ptr<detail::EmulationState> state_;
  std::unique_ptr<Listener> listener_;
};

}  // namespace convoy::dds
