// Static endpoint discovery (the narrow_radio set): the ids and the document, pure; and a
// vehicle, a ground station and the sim server's clock matched through it, every kind of
// message arriving on the right reader.

#include "convoy/dds/static_discovery.h"

#include <gtest/gtest.h>

#include <chrono>
#include <set>
#include <thread>

#include "convoy/common/validation.h"
#include "convoy/dds/dds_fleet_port.h"
#include "convoy/dds/participant.h"
#include "convoy/dds/topics.h"
#include "convoy/dds/vehicle_bus.h"

namespace convoy::dds {
namespace {

constexpr int kDomainStatic = 149;  // ctest runs tests in parallel: a domain of its own

TEST(StaticDiscovery, IdsAreUniqueOverTheWholeFleet) {
  std::set<int> ids;
  for (int p = 0; p < 20; ++p) {
    for (const std::string& role : all_roles()) {
      for (const bool writer : {true, false}) {
        const int id = endpoint_user_id(role, writer, p);
        EXPECT_GT(id, 0);
        EXPECT_TRUE(ids.insert(id).second) << role << " " << p;
        EXPECT_LT(id, kIdsPerParticipant * (p + 1));
      }
    }
  }
  EXPECT_THROW(endpoint_user_id("no_such_role", true, 0), DdsError);
}

TEST(StaticDiscovery, TheDocumentNumbersEachParticipantOn) {
  const std::vector<StaticEndpoint> e = {
      {1, true, "convoy/bid", "convoy_idl::Bid", true, true, false},
      {2, false, "convoy/bid", "convoy_idl::Bid", true, true, false}};
  const std::string x = static_edp_xml({"agent_a<b", "convoy_gs"}, e);
  EXPECT_NE(x.find("<name>agent_a&lt;b</name>"), std::string::npos);
  EXPECT_NE(x.find("<writer><userId>1</userId>"), std::string::npos);
  EXPECT_NE(x.find("<reader><userId>2</userId>"), std::string::npos);
  EXPECT_NE(x.find("<writer><userId>33</userId>"), std::string::npos);
  EXPECT_NE(x.find("<reader><userId>34</userId>"), std::string::npos);
  EXPECT_NE(x.find("<topicKind>WITH_KEY</topicKind><reliabilityQos>RELIABLE_RELIABILITY_QOS"),
            std::string::npos);
  EXPECT_NE(x.find("VOLATILE_DURABILITY_QOS"), std::string::npos);
  EXPECT_EQ(fleet_participant_names({"abe", "ben"}),
            (std::vector<std::string>{"agent_abe", "agent_ben", "convoy_gs", "sim_server_clock",
                                      "inject_faults"}));
}

TEST(StaticDiscovery, EveryFleetRoleIsDescribedWithItsProfilesQos) {
  DdsOptions o;
  o.qos_set = "narrow_radio";
  const QosLibrary narrow = QosLibrary::load(o, all_roles());
  const std::vector<StaticEndpoint> e = fleet_endpoints(narrow);
  ASSERT_EQ(e.size(), 16u);  // 8 fleet roles, a writer and a reader each
  for (const StaticEndpoint& s : e) {
    if (s.topic == kTrajectoryPointTopic) {
      EXPECT_TRUE(s.reliable);
      EXPECT_TRUE(s.transient_local);
    }
    if (s.topic == kNodeReportTopic) {
      EXPECT_FALSE(s.reliable);
    }
  }
}

TEST(StaticDiscovery, AParticipantOutsideTheFleetIsRefusedClearly) {
  DdsOptions o;
  o.qos_set = "narrow_radio";
  const QosLibrary no_names = QosLibrary::load(o, all_roles());
  EXPECT_THROW(Participant(no_names, kDomainStatic, "agent_abe", nullptr, nullptr), DdsError);
  o.fleet_vehicles = {"abe"};
  const QosLibrary named = QosLibrary::load(o, all_roles());
  EXPECT_THROW(Participant(named, kDomainStatic, "agent_zed", nullptr, nullptr), DdsError);
}

TEST(StaticDiscovery, AGroundStationHearsAVehicleAndTheClock) {
  DdsOptions o;
  o.qos_set = "narrow_radio";
  o.fleet_vehicles = {"abe", "ben"};
  const QosLibrary q = QosLibrary::load(o, all_roles());
  Participant pa(q, kDomainStatic, vehicle_participant_name("abe"), nullptr, nullptr);
  Participant pg(q, kDomainStatic, "convoy_gs", nullptr, nullptr);
  Participant ps(q, kDomainStatic, "sim_server_clock", nullptr, nullptr);
  DdsFleetPort a(pa, "abe");
  DdsFleetPort g(pg, "gs", FleetEndpoint::kGroundStation);
  ClockWriter clock_w(ps);
  ClockReader clock_r(pg);
  std::set<std::size_t> kinds;
  bool clock = false;
  const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(10);
  for (std::uint64_t i = 1;
       std::chrono::steady_clock::now() < until && !(kinds.size() == 7 && clock); ++i) {
    a.publish(fleet::NodeReport{"abe", 1.0, 2.0, 45.0, 1.1, 13.5, fleet::Role::kFollower});
    fleet::ConvoyStatus st;
    st.vehicle = "abe";
    st.stamp_s = static_cast<double>(i);
    a.publish(st);
    if (i == 1) {
      a.publish(fleet::TrajectoryPoint{"abe", "ben", 1, 1, 10.5, -3.25, 11.0, 1.2, 90.0, 1.5});
      fleet::Task task;
      task.task_id = 7;
      task.kind = fleet::TaskKind::kConvoy;
      task.issuer = "abe";
      task.target = "abe";
      a.publish(task);
      a.publish(fleet::Bid{7, "abe", 12.25, 12.6});
      a.publish(fleet::GroundCommand{
          .kind = fleet::GroundCommandKind::kHalt, .stamp_s = 1.0, .command_id = 1, .vehicle = {}});
    }
    a.publish(fleet::NeighbourError{"abe", 2, 0.75, -0.1, static_cast<double>(i)});
    clock_w.publish(static_cast<double>(i), 1.0, i);
    g.wait_for_data(0.1);
    for (auto& m : g.take_inbox()) kinds.insert(m.index());
    clock |= clock_r.now_s(0.0).has_value();
  }
  EXPECT_EQ(kinds.size(), 7u);  // every kind, each on its own reader
  EXPECT_TRUE(clock);
}

}  // namespace
}  // namespace convoy::dds
