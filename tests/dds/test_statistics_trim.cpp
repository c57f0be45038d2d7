// The statistics trim: the pure length rule on hand-made RTPS datagrams, and the narrow-radio
// fleet participant exchanging every kind of fleet message through the trimming transport, with
// no statistics submessage on the wire.

#include "convoy/dds/statistics_trim.h"

#include <gtest/gtest.h>

#include <fastdds/rtps/transport/ChainingTransport.h>
#include <fastdds/rtps/transport/ChainingTransportDescriptor.h>
#include <algorithm>
#include <atomic>
#include <chrono>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include "convoy/dds/dds_fleet_port.h"
#include "convoy/dds/participant.h"
#include "convoy/dds/topics.h"

namespace convoy::dds {
namespace {

constexpr int kDomainTrim = 150;  // ctest runs tests in parallel: a domain each
constexpr int kDomainAnnounce = 148;

std::vector<std::uint8_t> rtps_header() {
  std::vector<std::uint8_t> d = {'R', 'T', 'P', 'S', 2, 3, 1, 15};
  d.resize(20, 0xab);  // GUID prefix
  return d;
}

// A submessage of `id` with a body of `body` bytes, its length in the byte order of `little`.
void add_submessage(std::vector<std::uint8_t>& d, std::uint8_t id, std::size_t body, bool little) {
  d.push_back(id);
  d.push_back(little ? 0x01 : 0x00);
  const auto lo = static_cast<std::uint8_t>(body & 0xff);
  const auto hi = static_cast<std::uint8_t>(body >> 8);
  d.push_back(little ? lo : hi);
  d.push_back(little ? hi : lo);
  d.insert(d.end(), body, 0x11);
}

TEST(TrimmedSize, DropsATrailingStatisticsSubmessage) {
  auto d = rtps_header();
  add_submessage(d, 0x09, 8, true);    // INFO_TS
  add_submessage(d, 0x15, 300, true);  // DATA
  const std::size_t without = d.size();
  add_submessage(d, 0x80, 56, true);
  EXPECT_EQ(d.size(), without + 60);
  EXPECT_EQ(trimmed_size(d.data(), d.size()), without);
}

TEST(TrimmedSize, BigEndianSubmessagesToo) {
  auto d = rtps_header();
  add_submessage(d, 0x07, 28, false);  // HEARTBEAT, big-endian
  const std::size_t without = d.size();
  add_submessage(d, 0x80, 56, false);
  EXPECT_EQ(trimmed_size(d.data(), d.size()), without);
}

TEST(TrimmedSize, LeavesEverythingElseAlone) {
  auto plain = rtps_header();
  add_submessage(plain, 0x15, 40, true);
  EXPECT_EQ(trimmed_size(plain.data(), plain.size()), plain.size());
  // Statistics not last.
  auto middle = rtps_header();
  add_submessage(middle, 0x80, 56, true);
  add_submessage(middle, 0x15, 40, true);
  EXPECT_EQ(trimmed_size(middle.data(), middle.size()), middle.size());
  // The only submessage: an RTPS message is never sent empty.
  auto only = rtps_header();
  add_submessage(only, 0x80, 56, true);
  EXPECT_EQ(trimmed_size(only.data(), only.size()), only.size());
  // A length running past the end, a truncated header, not RTPS at all.
  auto bad = rtps_header();
  add_submessage(bad, 0x15, 40, true);
  add_submessage(bad, 0x80, 56, true);
  bad.resize(bad.size() - 1);
  EXPECT_EQ(trimmed_size(bad.data(), bad.size()), bad.size());
  EXPECT_EQ(trimmed_size(plain.data(), 10), 10u);
  std::vector<std::uint8_t> junk(100, 0x80);
  EXPECT_EQ(trimmed_size(junk.data(), junk.size()), junk.size());
  EXPECT_EQ(trimmed_size(nullptr, 0), 0u);
}

TEST(DatagramToSend, PadsWhereTheTransportLooksForStatistics) {
  auto d = rtps_header();
  add_submessage(d, 0x15, 300, true);
  const std::size_t without = d.size();
  d[without - 60] = 0x80;  // a payload byte at the place the UDP transport checks
  add_submessage(d, 0x80, 56, true);
  std::vector<std::uint8_t> out;
  datagram_to_send(d.data(), d.size(), out);
  ASSERT_EQ(out.size(), without + 4);  // one PAD submessage
  EXPECT_TRUE(std::equal(out.begin(), out.begin() + static_cast<long>(without), d.begin()));
  EXPECT_EQ(out[without], 0x01);
  EXPECT_NE(out[out.size() - 60], 0x80);
  // A datagram with its byte 60 from the end 0x80 in a run of them: as many pads as needed.
  auto run = rtps_header();
  add_submessage(run, 0x15, 300, true);
  const std::size_t body = run.size();
  for (std::size_t i = body - 72; i < body; ++i) run[i] = 0x80;
  add_submessage(run, 0x80, 56, true);
  datagram_to_send(run.data(), run.size(), out);
  EXPECT_NE(out[out.size() - 60], 0x80);
  EXPECT_LE(out.size(), body + 64);
  // Nothing to trim: sent as it is.
  auto plain = rtps_header();
  add_submessage(plain, 0x15, 100, true);
  datagram_to_send(plain.data(), plain.size(), out);
  EXPECT_EQ(out, plain);
}

// Records what the trim hands down to UDP.
std::atomic<int> g_datagrams{0};
std::atomic<int> g_with_statistics{0};

class RecordingDescriptor final : public eprosima::fastdds::rtps::ChainingTransportDescriptor {
 public:
  using ChainingTransportDescriptor::ChainingTransportDescriptor;
  eprosima::fastdds::rtps::TransportInterface* create_transport() const override;
};

class Recording final : public eprosima::fastdds::rtps::ChainingTransport {
 public:
  explicit Recording(const RecordingDescriptor& d) : ChainingTransport(d), d_(d) {}
  eprosima::fastdds::rtps::TransportDescriptorInterface* get_configuration() override {
    return &d_;
  }
  bool send(eprosima::fastrtps::rtps::SenderResource* low,
            const eprosima::fastrtps::rtps::octet* buffer, std::uint32_t size,
            eprosima::fastdds::rtps::LocatorsIterator* begin,
            eprosima::fastdds::rtps::LocatorsIterator* end,
            const std::chrono::steady_clock::time_point& timeout) override {
    ++g_datagrams;
    // A datagram that still ends with statistics would be trimmed again.
    if (trimmed_size(buffer, size) != size) ++g_with_statistics;
    return low->send(buffer, size, begin, end, timeout);
  }
  void receive(eprosima::fastdds::rtps::TransportReceiverInterface* next,
               const eprosima::fastrtps::rtps::octet* buffer, std::uint32_t size,
               const eprosima::fastrtps::rtps::Locator_t& local,
               const eprosima::fastrtps::rtps::Locator_t& remote) override {
    next->OnDataReceived(buffer, size, local, remote);
  }

 private:
  RecordingDescriptor d_;
};

eprosima::fastdds::rtps::TransportInterface* RecordingDescriptor::create_transport() const {
  return new Recording(*this);
}

TEST(StatisticsTrim, OnlyTheNarrowRadioProfileTrims) {
  DdsOptions o;
  const QosLibrary plain = QosLibrary::load(o, all_roles());
  o.qos_set = "narrow_radio";
  const QosLibrary narrow = QosLibrary::load(o, all_roles());
  auto* f = eprosima::fastdds::dds::DomainParticipantFactory::get_instance();
  eprosima::fastdds::dds::DomainParticipantQos q;
  ASSERT_EQ(f->get_participant_qos_from_profile(plain.fleet_participant_profile(), q),
            eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK);
  EXPECT_FALSE(install_statistics_trim(q));
  ASSERT_EQ(f->get_participant_qos_from_profile(narrow.fleet_participant_profile(), q),
            eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK);
  EXPECT_TRUE(install_statistics_trim(q));
}

TEST(StatisticsTrim, TrimmedDatagramsCarryTheFleetTraffic) {
  DdsOptions o;
  o.qos_set = "narrow_radio";
  o.fleet_vehicles = {"abe", "ben"};  // its static discovery knows the fleet
  const QosLibrary narrow = QosLibrary::load(o, all_roles());
  Participant pa(narrow, kDomainTrim, "agent_abe", nullptr, nullptr);
  Participant pb(narrow, kDomainTrim, "agent_ben", nullptr, nullptr);
  DdsFleetPort a(pa, "abe");
  DdsFleetPort b(pb, "ben");
  for (int i = 0; i < 300 && a.matched_point_readers() < 1; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  ASSERT_GE(a.matched_point_readers(), 1u);
  std::this_thread::sleep_for(std::chrono::milliseconds(200));
  a.publish(fleet::TrajectoryPoint{"abe", "ben", 1, 42, 10.5, -3.25, 11.0, 1.2, 90.0, 1.5});
  a.publish(fleet::NodeReport{"abe", 1.0, 2.0, 45.0, 1.1, 13.5, fleet::Role::kFollower});
  a.publish(fleet::Bid{7, "abe", 12.25, 12.6});
  std::vector<fleet::FleetMessage> got;
  const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(5);
  while (got.size() < 3 && std::chrono::steady_clock::now() < until) {
    b.wait_for_data(0.05);
    for (auto& m : b.take_inbox()) got.push_back(std::move(m));
  }
  EXPECT_EQ(got.size(), 3u);
}

// Counts the datagrams a participant of `profile` sends in its first announcements, and how
// many of them end with a statistics submessage.
std::pair<int, int> record_announcements(const std::string& profile, bool trim) {
  auto* f = eprosima::fastdds::dds::DomainParticipantFactory::get_instance();
  eprosima::fastdds::dds::DomainParticipantQos q;
  EXPECT_EQ(f->get_participant_qos_from_profile(profile, q),
            eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK);
  for (auto& t : q.transport().user_transports) t = std::make_shared<RecordingDescriptor>(t);
  EXPECT_EQ(install_statistics_trim(q), trim);
  // Only the transport is under test: simple discovery, which needs no fleet description.
  q.wire_protocol().builtin.discovery_config.use_STATIC_EndpointDiscoveryProtocol = false;
  q.wire_protocol().builtin.discovery_config.use_SIMPLE_EndpointDiscoveryProtocol = true;
  g_datagrams = 0;
  g_with_statistics = 0;
  auto* p = f->create_participant(kDomainAnnounce, q);
  EXPECT_NE(p, nullptr);
  for (int i = 0; i < 300 && g_datagrams.load() < 3; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  if (p != nullptr) f->delete_participant(p);
  return {g_datagrams.load(), g_with_statistics.load()};
}

TEST(StatisticsTrim, NothingLeavesWithStatistics) {
  DdsOptions o;
  const QosLibrary plain = QosLibrary::load(o, all_roles());
  o.qos_set = "narrow_radio";
  const QosLibrary narrow = QosLibrary::load(o, all_roles());
  // This Fast DDS build does add them (else the trim has nothing to do)...
  const auto [sent, with] = record_announcements(plain.fleet_participant_profile(), false);
  EXPECT_GE(sent, 3);
  EXPECT_EQ(with, sent);
  // ...and the narrow radio's participant sends none.
  const auto [sent_narrow, with_narrow] =
      record_announcements(narrow.fleet_participant_profile(), true);
  EXPECT_GE(sent_narrow, 3);
  EXPECT_EQ(with_narrow, 0);
}

}  // namespace
}  // namespace convoy::dds
