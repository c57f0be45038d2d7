// The unicast discovery range fitted to the fleet: the pure rule, the profile's descriptors
// copied and not changed, other transports untouched, and two participants of a fitted fleet
// still find each other.
#include "convoy/dds/discovery_range.h"

#include <gtest/gtest.h>

#include <fastdds/rtps/transport/UDPv4TransportDescriptor.h>
#include <chrono>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/domain/qos/DomainParticipantQos.hpp>
#include <thread>

#include "convoy/dds/dds_fleet_port.h"
#include "convoy/dds/participant.h"
#include "convoy/dds/qos_library.h"
#include "convoy/dds/topics.h"

namespace convoy::dds {
namespace {

constexpr int kDomainFitted = 174;  // ctest runs tests in parallel: a domain each

using eprosima::fastdds::rtps::UDPv4TransportDescriptor;

eprosima::fastdds::dds::DomainParticipantQos profile_qos(const std::string& profile) {
  DdsOptions o;
  QosLibrary::load(o, all_roles());
  eprosima::fastdds::dds::DomainParticipantQos q;
  EXPECT_EQ(eprosima::fastdds::dds::DomainParticipantFactory::get_instance()
                ->get_participant_qos_from_profile(profile, q),
            eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK);
  return q;
}

std::uint32_t udp_range(const eprosima::fastdds::dds::DomainParticipantQos& q) {
  for (const auto& t : q.transport().user_transports) {
    if (const auto* udp = dynamic_cast<const UDPv4TransportDescriptor*>(t.get())) {
      return udp->maxInitialPeersRange;
    }
  }
  return 0;
}

TEST(DiscoveryRange, TheFleetAndItsSpareIdsAtMostTheProfilesRange) {
  EXPECT_EQ(fleet_peers_range(5, 64), 5u + kSpareParticipantIds);
  EXPECT_EQ(fleet_peers_range(50, 64), 64u);  // never raised
  EXPECT_EQ(fleet_peers_range(2, 4), 4u);
  EXPECT_EQ(fleet_peers_range(0, 64), 64u);  // fleet unknown: the profile's
}

TEST(DiscoveryRange, TheProfilesDescriptorIsCopiedAndOtherTransportsKept) {
  auto q = profile_qos("convoy_participant");
  ASSERT_EQ(udp_range(q), 64u);
  EXPECT_EQ(fit_discovery_range(q, 5), 1);
  EXPECT_EQ(udp_range(q), 5u + kSpareParticipantIds);
  EXPECT_EQ(udp_range(profile_qos("convoy_participant")), 64u);  // the profile unchanged
  EXPECT_EQ(fit_discovery_range(q, 5), 0);                       // already fitted

  auto shm = profile_qos("convoy_participant_shm");
  const std::size_t transports = shm.transport().user_transports.size();
  ASSERT_EQ(transports, 2u);
  EXPECT_EQ(fit_discovery_range(shm, 5), 1);
  EXPECT_EQ(shm.transport().user_transports.size(), transports);
  EXPECT_EQ(udp_range(shm), 5u + kSpareParticipantIds);
}

TEST(DiscoveryRange, ParticipantsOfAFittedFleetFindEachOther) {
  DdsOptions o;
  o.fleet_vehicles = {"abe", "ben"};
  const QosLibrary qos = QosLibrary::load(o, all_roles());
  Participant pa(qos, kDomainFitted, "agent_abe", nullptr, nullptr);
  Participant pb(qos, kDomainFitted, "agent_ben", nullptr, nullptr);
  DdsFleetPort a(pa, "abe");
  DdsFleetPort b(pb, "ben");
  for (int i = 0; i < 500 && a.matched_point_readers() < 1; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  EXPECT_GE(a.matched_point_readers(), 1u);
}

}  // namespace
}  // namespace convoy::dds
