// The fleet port on DDS between two participants of one process (loopback profile, a domain
// of its own): every kind of fleet message arrives converted back intact, own samples are not
// delivered back, and a participant that goes away is reported lost.

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <functional>
#include <string>
#include <thread>
#include <vector>

#include "convoy/dds/dds_fleet_port.h"
#include "convoy/dds/topics.h"
#include "convoy/dds/wire.h"
#include "convoy_typesPubSubTypes.h"

namespace convoy::dds {
namespace {

// ctest runs each test in its own process, in parallel: each gets its own domain.
constexpr int kDomainEveryKind = 151;
constexpr int kDomainBids = 152;
constexpr int kDomainLost = 153;
constexpr int kDomainUnknownKind = 154;
constexpr int kDomainBadPayload = 160;
constexpr int kDomainRestarted = 161;

QosLibrary test_qos() {
  return QosLibrary::load(DdsOptions{}, all_roles());
}

std::vector<fleet::FleetMessage> collect(DdsFleetPort& port, std::size_t want, double timeout_s) {
  std::vector<fleet::FleetMessage> all;
  const auto until = std::chrono::steady_clock::now() +
                     std::chrono::milliseconds(static_cast<int>(timeout_s * 1000));
  while (all.size() < want && std::chrono::steady_clock::now() < until) {
    port.wait_for_data(0.05);
    for (auto& m : port.take_inbox()) all.push_back(std::move(m));
  }
  return all;
}

void wait_matched(DdsFleetPort& port) {
  for (int i = 0; i < 200 && port.matched_point_readers() < 2; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
}

TEST(DdsFleetPort, EveryKindArrivesIntactAndOwnSamplesStayHome) {
  const QosLibrary qos = test_qos();
  Participant pa(qos, kDomainEveryKind, "test_abe");
  Participant pb(qos, kDomainEveryKind, "test_ben");
  DdsFleetPort a(pa, "abe");
  DdsFleetPort b(pb, "ben");
  wait_matched(a);
  wait_matched(b);
  std::this_thread::sleep_for(std::chrono::milliseconds(200));

  fleet::Task task;
  task.task_id = 7;
  task.kind = fleet::TaskKind::kConvoy;
  task.issuer = "abe";
  task.posted_s = 12.5;
  task.points = {{1, 2}, {3, 4}};
  task.laps = 2;
  task.speed_mps = 1.2;
  task.target = "abe";
  task.target_x_m = 5;
  task.target_y_m = 6;
  task.chain = {"cal", "abe"};
  a.publish(task);
  a.publish(fleet::Bid{7, "abe", 12.25, 12.6});
  a.publish(fleet::TrajectoryPoint{"abe", "ben", 1, 42, 10.5, -3.25, 11.0, 1.2, 90.0, 1.5});
  a.publish(fleet::NeighbourError{"abe", 2, 0.75, -0.1, 13.0});
  a.publish(fleet::NodeReport{"abe", 1.0, 2.0, 45.0, 1.1, 13.5, fleet::Role::kFollower});
  fleet::ConvoyStatus st;
  st.vehicle = "abe";
  st.role = fleet::Role::kFollower;
  st.target = "cal";
  st.rank = 2;
  st.in_range = true;
  st.stamp_s = 14.0;
  st.peers_heard = 4;
  a.publish(st);
  a.publish(fleet::GroundCommand{
      .kind = fleet::GroundCommandKind::kHalt, .stamp_s = 15.0, .command_id = 1, .vehicle = {}});

  const auto got = collect(b, 7, 5.0);
  ASSERT_EQ(got.size(), 7u);
  int seen = 0;
  for (const auto& m : got) {
    if (const auto* t = std::get_if<fleet::Task>(&m)) {
      EXPECT_EQ(t->task_id, 7u);
      EXPECT_EQ(t->kind, fleet::TaskKind::kConvoy);
      EXPECT_EQ(t->points.size(), 2u);
      EXPECT_DOUBLE_EQ(t->points[1].y_m, 4.0);
      EXPECT_EQ(t->chain, (std::vector<std::string>{"cal", "abe"}));
      ++seen;
    } else if (const auto* bid = std::get_if<fleet::Bid>(&m)) {
      EXPECT_EQ(bid->bidder, "abe");
      EXPECT_DOUBLE_EQ(bid->cost_m, 12.25);
      ++seen;
    } else if (const auto* p = std::get_if<fleet::TrajectoryPoint>(&m)) {
      EXPECT_EQ(p->seq, 42u);
      EXPECT_EQ(p->recipient, "ben");
      EXPECT_DOUBLE_EQ(p->turn_rate_degps, 1.5);
      ++seen;
    } else if (const auto* e = std::get_if<fleet::NeighbourError>(&m)) {
      EXPECT_EQ(e->rank, 2);
      EXPECT_DOUBLE_EQ(e->range_error_m, 0.75);
      ++seen;
    } else if (const auto* n = std::get_if<fleet::NodeReport>(&m)) {
      EXPECT_EQ(n->role, fleet::Role::kFollower);
      ++seen;
    } else if (const auto* s = std::get_if<fleet::ConvoyStatus>(&m)) {
      EXPECT_TRUE(s->in_range);
      EXPECT_EQ(s->target, "cal");
      EXPECT_EQ(s->peers_heard, 4);
      ++seen;
    } else if (const auto* g = std::get_if<fleet::GroundCommand>(&m)) {
      EXPECT_EQ(g->kind, fleet::GroundCommandKind::kHalt);
      ++seen;
    }
  }
  EXPECT_EQ(seen, 7);
  // Nothing comes back to the sender.
  EXPECT_TRUE(collect(a, 1, 0.3).empty());
}

TEST(DdsFleetPort, BidsFromSeveralBiddersAllArrive) {
  const QosLibrary qos = test_qos();
  Participant pa(qos, kDomainBids, "test_abe");
  Participant pb(qos, kDomainBids, "test_ben");
  Participant pc(qos, kDomainBids, "test_cal");
  DdsFleetPort a(pa, "abe");
  DdsFleetPort b(pb, "ben");
  DdsFleetPort c(pc, "cal");
  std::this_thread::sleep_for(std::chrono::milliseconds(500));
  a.publish(fleet::Bid{3, "abe", 10.0, 1.0});
  b.publish(fleet::Bid{3, "ben", 11.0, 1.0});
  const auto got = collect(c, 2, 3.0);
  ASSERT_EQ(got.size(), 2u);
}

TEST(DdsFleetPort, AVehicleThatLeavesIsReportedLost) {
  const QosLibrary qos = test_qos();
  Participant pb(qos, kDomainLost, "test_ben");
  DdsFleetPort b(pb, "ben");
  {
    Participant pa(qos, kDomainLost, "test_abe");
    DdsFleetPort a(pa, "abe");
    std::this_thread::sleep_for(std::chrono::milliseconds(300));
    a.publish(fleet::NodeReport{"abe", 1.0, 2.0, 45.0, 1.1, 13.5, fleet::Role::kFollower});
    ASSERT_EQ(collect(b, 1, 3.0).size(), 1u);
  }
  std::vector<std::string> lost;
  for (int i = 0; i < 100 && lost.empty(); ++i) {
    b.wait_for_data(0.05);
    b.take_inbox();
    lost = b.take_lost_peers();
  }
  ASSERT_EQ(lost.size(), 1u);
  EXPECT_EQ(lost[0], "abe");
}

// A vehicle killed and started again under its name is a new participant whose reports
// come from a new writer, before the old one's liveliness lapses: the old one is reported lost
// at once, and only once.
TEST(DdsFleetPort, AVehicleRestartedUnderItsNameIsReportedLostOnce) {
  const QosLibrary qos = test_qos();
  Participant pb(qos, kDomainRestarted, "test_ben");
  DdsFleetPort b(pb, "ben");
  Participant old_pa(qos, kDomainRestarted, "test_abe");
  DdsFleetPort old_a(old_pa, "abe");
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  old_a.publish(fleet::NodeReport{"abe", 1.0, 2.0, 45.0, 1.1, 13.5, fleet::Role::kFollower});
  ASSERT_EQ(collect(b, 1, 3.0).size(), 1u);
  EXPECT_TRUE(b.take_lost_peers().empty());
  old_a.publish(fleet::NodeReport{"abe", 1.5, 2.0, 45.0, 1.1, 14.0, fleet::Role::kFollower});
  ASSERT_EQ(collect(b, 1, 3.0).size(), 1u);
  EXPECT_TRUE(b.take_lost_peers().empty());  // the same writer again: nothing new

  Participant new_pa(qos, kDomainRestarted, "test_abe_2");
  DdsFleetPort new_a(new_pa, "abe");
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  for (double t : {20.0, 20.5}) {
    new_a.publish(fleet::NodeReport{"abe", 1.0, 2.0, 45.0, 0.0, t, fleet::Role::kIdle});
    ASSERT_EQ(collect(b, 1, 3.0).size(), 1u);
  }
  EXPECT_EQ(b.take_lost_peers(), (std::vector<std::string>{"abe"}));
  EXPECT_TRUE(b.take_lost_peers().empty());
}

// A command kind this build does not know (a newer ground station, or garbage) is dropped and
// counted at the port; it is never read as some other command.
TEST(DdsFleetPort, ACommandOfAnUnknownKindIsDroppedAndCounted) {
  const QosLibrary qos = test_qos();
  Participant pg(qos, kDomainUnknownKind, "test_gs");
  Participant pa(qos, kDomainUnknownKind, "test_abe");
  DdsFleetPort abe(pa, "abe");
  fdds::DataWriter* w = pg.writer(
      pg.topic<convoy_idl::GroundCommandPubSubType>(kGroundCommandTopic), kRoleGroundCommand);
  fdds::PublicationMatchedStatus matched;
  for (int i = 0; i < 300 && matched.current_count < 1; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
    w->get_publication_matched_status(matched);
  }
  ASSERT_GE(matched.current_count, 1);
  convoy_idl::GroundCommand unknown;
  unknown.kind(static_cast<convoy_idl::GroundCommandKind>(7));
  unknown.issuer("gs");
  unknown.command_id(41);
  w->write(&unknown);
  convoy_idl::GroundCommand halt = unknown;
  halt.kind(convoy_idl::COMMAND_HALT);
  halt.command_id(42);
  w->write(&halt);
  const auto got = collect(abe, 2, 5.0);
  ASSERT_EQ(got.size(), 1u);
  const auto* g = std::get_if<fleet::GroundCommand>(&got[0]);
  ASSERT_NE(g, nullptr);
  EXPECT_EQ(g->kind, fleet::GroundCommandKind::kHalt);
  EXPECT_EQ(g->command_id, 42u);
  EXPECT_EQ(abe.counters().unknown_kind, 1u);
}

// Writes raw bytes as the payload of a type name: what any participant on the domain can send.
class RawType final : public fdds::TopicDataType {
 public:
  explicit RawType(const std::string& name) {
    setName(name.c_str());
    m_typeSize = 1024;
    m_isGetKeyDefined = true;
  }
  bool serialize(void* data, eprosima::fastrtps::rtps::SerializedPayload_t* payload) override {
    const auto* bytes = static_cast<std::vector<std::uint8_t>*>(data);
    std::copy(bytes->begin(), bytes->end(), payload->data);
    payload->length = static_cast<std::uint32_t>(bytes->size());
    return true;
  }
  bool deserialize(eprosima::fastrtps::rtps::SerializedPayload_t*, void*) override { return false; }
  std::function<std::uint32_t()> getSerializedSizeProvider(void* data) override {
    const auto* bytes = static_cast<std::vector<std::uint8_t>*>(data);
    return [bytes] { return static_cast<std::uint32_t>(bytes->size()); };
  }
  void* createData() override { return new std::vector<std::uint8_t>(); }
  void deleteData(void* data) override { delete static_cast<std::vector<std::uint8_t>*>(data); }
  bool getKey(void*, eprosima::fastrtps::rtps::InstanceHandle_t* handle, bool) override {
    handle->value[0] = 1;  // one instance
    return true;
  }
};

// A payload that Fast CDR cannot read (an unknown encapsulation: fastddsgen's deserialize
// throws, found by tests/fuzz/fuzz_wire) is dropped at the reader; the process goes on and
// the next good sample arrives.
TEST(DdsFleetPort, APayloadThatCannotBeReadIsDroppedAndTheReaderGoesOn) {
  const QosLibrary qos = test_qos();
  Participant pr(qos, kDomainBadPayload, "test_raw");
  Participant pa(qos, kDomainBadPayload, "test_abe");
  Participant pb(qos, kDomainBadPayload, "test_ben");
  DdsFleetPort abe(pa, "abe");
  DdsFleetPort ben(pb, "ben");
  fdds::TypeSupport raw(new RawType(convoy_idl::NodeReportPubSubType().getName()));
  ASSERT_EQ(raw.register_type(pr.get()), eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK);
  fdds::Topic* topic =
      pr.get()->create_topic(kNodeReportTopic, raw.get_type_name(), fdds::TOPIC_QOS_DEFAULT);
  ASSERT_NE(topic, nullptr);
  fdds::DataWriter* w = pr.writer(topic, kRoleNodeReport);
  fdds::PublicationMatchedStatus matched;
  for (int i = 0; i < 300 && matched.current_count < 2; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
    w->get_publication_matched_status(matched);
  }
  ASSERT_GE(matched.current_count, 2);
  std::vector<std::uint8_t> bad = {0x00, 0x05, 0x00, 0x00, 4, 0, 0, 0, 'a', 'b', 'e', 0};
  ASSERT_TRUE(w->write(&bad));
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  EXPECT_NO_THROW(abe.take_inbox());
  ben.publish(fleet::NodeReport{"ben", 1.0, 2.0, 45.0, 1.1, 13.5, fleet::Role::kFollower});
  const auto got = collect(abe, 1, 5.0);
  ASSERT_EQ(got.size(), 1u);
  ASSERT_NE(std::get_if<fleet::NodeReport>(&got[0]), nullptr);
  EXPECT_EQ(std::get<fleet::NodeReport>(got[0]).vehicle, "ben");
}

TEST(Wire, GroundCommandsAndStatusesCarryIdsTargetsAndActivities) {
  fleet::GroundCommand c;
  c.kind = fleet::GroundCommandKind::kReturn;
  c.command_id = 77;
  c.vehicle = "ben";
  c.stamp_s = 12.5;
  const auto back = from_wire(to_wire(c, "gs"));
  ASSERT_TRUE(back.has_value());
  EXPECT_EQ(back->kind, fleet::GroundCommandKind::kReturn);
  EXPECT_EQ(back->command_id, 77u);
  EXPECT_EQ(back->vehicle, "ben");
  EXPECT_DOUBLE_EQ(back->stamp_s, 12.5);

  fleet::ConvoyStatus s;
  s.vehicle = "ben";
  s.activity = fleet::Activity::kJoining;
  s.halted = true;
  s.last_command_id = 77;
  s.route_complete = true;
  const auto status = from_wire(to_wire(s));
  ASSERT_TRUE(status.has_value());
  EXPECT_EQ(status->activity, fleet::Activity::kJoining);
  EXPECT_TRUE(status->halted);
  EXPECT_EQ(status->last_command_id, 77u);
  EXPECT_TRUE(status->route_complete);

  convoy_idl::ConvoyStatus odd = to_wire(s);
  odd.activity(static_cast<convoy_idl::Activity>(40));
  EXPECT_FALSE(from_wire(odd).has_value());
  convoy_idl::GroundCommand odd_command = to_wire(c, "gs");
  odd_command.kind(static_cast<convoy_idl::GroundCommandKind>(3));
  EXPECT_FALSE(from_wire(odd_command).has_value());
}

}  // namespace
}  // namespace convoy::dds
