#include "convoy/dds/discovery_range.h"

#include <fastdds/rtps/transport/UDPv4TransportDescriptor.h>
#include <algorithm>
#include <fastdds/dds/domain/qos/DomainParticipantQos.hpp>
#include <memory>

namespace convoy::dds {

std::uint32_t fleet_peers_range(std::size_t vehicles, std::uint32_t profile_range) {
  if (vehicles == 0) return profile_range;
  const std::size_t wanted = vehicles + kSpareParticipantIds;
  return static_cast<std::uint32_t>(std::min<std::size_t>(wanted, profile_range));
}

int fit_discovery_range(eprosima::fastdds::dds::DomainParticipantQos& qos, std::size_t vehicles) {
  using eprosima::fastdds::rtps::UDPv4TransportDescriptor;
  int cut = 0;
  for (auto& t : qos.transport().user_transports) {
    const auto* udp = dynamic_cast<const UDPv4TransportDescriptor*>(t.get());
    if (udp == nullptr) continue;
    const std::uint32_t range = fleet_peers_range(vehicles, udp->maxInitialPeersRange);
    if (range == udp->maxInitialPeersRange) continue;
    auto fitted = std::make_shared<UDPv4TransportDescriptor>(*udp);
    fitted->maxInitialPeersRange = range;
    t = fitted;
    ++cut;
  }
  return cut;
}

}  // namespace convoy::dds
