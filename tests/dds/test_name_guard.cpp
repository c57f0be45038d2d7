// One name per domain (name_guard.h): the rule, and two live participants of one name.

#include "convoy/dds/name_guard.h"

#include <gtest/gtest.h>

#include <chrono>
#include <thread>

#include "convoy/dds/participant.h"
#include "convoy/dds/topics.h"

namespace convoy::dds {
namespace {

NameClaim claim(const char* name, std::int64_t start_ns, std::uint8_t first) {
  NameClaim c{name, start_ns, {}};
  c.prefix[0] = first;
  return c;
}

TEST(NameGuard, TheYoungerOfTwoWithOneNameYields) {
  const NameClaim old = claim("agent_abe", 100, 9);
  const NameClaim young = claim("agent_abe", 200, 1);
  EXPECT_TRUE(yields_to(young, old));
  EXPECT_FALSE(yields_to(old, young));
}

TEST(NameGuard, OtherNamesAndItselfNeverConflict) {
  EXPECT_FALSE(yields_to(claim("agent_abe", 200, 1), claim("agent_ben", 100, 2)));
  EXPECT_FALSE(yields_to(claim("agent_abe", 200, 1), claim("agent_abe", 100, 1)));  // same GUID
}

TEST(NameGuard, ATieOfStartTimesGoesToTheLowerGuid) {
  EXPECT_TRUE(yields_to(claim("sim_server", 100, 5), claim("sim_server", 100, 4)));
  EXPECT_FALSE(yields_to(claim("sim_server", 100, 4), claim("sim_server", 100, 5)));
}

constexpr int kDomain = 173;
constexpr int kDomainAwait = 175;  // ctest runs tests in parallel: a domain each

TEST(NameGuard, ASecondParticipantOfOneNameSeesTheFirstAndTheFirstGoesOn) {
  DdsOptions o;
  const QosLibrary qos = QosLibrary::load(o, all_roles());
  Participant first(qos, kDomain, "agent_abe");
  std::this_thread::sleep_for(std::chrono::milliseconds(5));
  Participant second(qos, kDomain, "agent_abe");
  Participant other(qos, kDomain, "agent_ben");
  const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(10);
  while (!second.name_conflict() && std::chrono::steady_clock::now() < until) {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  ASSERT_TRUE(second.name_conflict().has_value());
  EXPECT_EQ(second.name_conflict()->name, "agent_abe");
  std::this_thread::sleep_for(std::chrono::milliseconds(300));  // time to hear the second too
  EXPECT_FALSE(first.name_conflict().has_value());
  EXPECT_FALSE(other.name_conflict().has_value());
}

// What a process calls before it creates its writers: the second of one name learns of the
// first within the wait, and the first waits it out without a conflict.
TEST(NameGuard, AwaitingTheClaimsFindsTheOlderParticipantBeforeAnythingIsWritten) {
  DdsOptions o;
  const QosLibrary qos = QosLibrary::load(o, all_roles());
  Participant first(qos, kDomainAwait, "sim_server");
  std::this_thread::sleep_for(std::chrono::milliseconds(5));
  Participant second(qos, kDomainAwait, "sim_server");
  const auto conflict = second.await_name_claims();
  ASSERT_TRUE(conflict.has_value());
  EXPECT_EQ(conflict->name, "sim_server");
  EXPECT_FALSE(first.await_name_claims().has_value());
}

}  // namespace
}  // namespace convoy::dds
