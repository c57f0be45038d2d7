#pragma once
// Unicast discovery on one host sizes its reach to the fleet. Without multicast (loopback has
// none) a participant announces itself every leaseAnnouncement to each port an initial peer
// without a port expands to: one per participant id, 0 to maxInitialPeersRange - 1, whether
// anyone listens there or not. With the range at 64, the announcements of a five-vehicle run
// were 30 % of all its datagrams (docs/performance.md). Participant ids are handed out per
// domain from 0 up, so a fleet of N vehicles needs about N of them in each of its domains,
// plus the sim server, ground stations and tools: the range is cut to that, never raised.

#include <cstddef>
#include <cstdint>

namespace eprosima::fastdds::dds {
class DomainParticipantQos;
}

namespace convoy::dds {

/// Participant ids reached beyond one per vehicle: the sim server, ground stations (log,
/// status, serve), one-shot CLI commands and observers running at once in a domain.
inline constexpr std::uint32_t kSpareParticipantIds = 16;

/// The initial-peers range for a fleet of `vehicles` under a profile range of `profile_range`:
/// vehicles + kSpareParticipantIds, at most profile_range; profile_range if vehicles is 0
/// (the fleet is not known). Pure.
std::uint32_t fleet_peers_range(std::size_t vehicles, std::uint32_t profile_range);

/// Gives every UDPv4 user transport of `qos` the range fleet_peers_range(vehicles, its own);
/// the descriptors are copied, not changed where the profile shares them. Returns how many it
/// cut.
int fit_discovery_range(eprosima::fastdds::dds::DomainParticipantQos& qos, std::size_t vehicles);

}  // namespace convoy::dds
