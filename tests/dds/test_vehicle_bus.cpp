// The vehicle bus between a sim server's and an agent's participant in one process (loopback
// profile, a domain of its own per test): the agent hears its own hull's navigation, on the
// DDS thread when it listens, the newest of each delivery, bad samples counted and never
// passed on; after stop_listening() nothing more is called; commands reach the sim side.

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "convoy/dds/topics.h"
#include "convoy/dds/vehicle_bus.h"
#include "convoy/dds/wire.h"
#include "convoy_typesPubSubTypes.h"

namespace convoy::dds {
namespace {

// ctest runs each test in its own process, in parallel: each gets its own domain.
constexpr int kDomainListen = 176;
constexpr int kDomainStop = 177;
constexpr int kDomainCommands = 178;

QosLibrary test_qos() {
  return QosLibrary::load(DdsOptions{}, all_roles());
}

NavState nav_at(double stamp_s) {
  NavState n;
  n.x_m = 10.0 + stamp_s;
  n.y_m = -5.0;
  n.heading_deg = 90.0;
  n.speed_mps = 1.2;
  n.stamp_s = stamp_s;
  return n;
}

template <typename Pred>
bool eventually(Pred pred, double timeout_s = 5.0) {
  const auto until = std::chrono::steady_clock::now() +
                     std::chrono::milliseconds(static_cast<int>(timeout_s * 1000));
  while (std::chrono::steady_clock::now() < until) {
    if (pred()) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return pred();
}

// A sim server's and an agent's side of one hull's bus, on a domain of their own, matched.
struct Bus {
  explicit Bus(int domain)
      : qos(test_qos()),
        sim_p(qos, domain, "test_sim"),
        agent_p(qos, domain, "test_agent_abe"),
        sim(sim_p, {"abe"}),
        link(agent_p, "abe") {
    connected = eventually([&] { return sim.connected(0); });
  }
  QosLibrary qos;
  Participant sim_p;
  Participant agent_p;
  SimBusLink sim;
  AgentBusLink link;
  bool connected = false;
};

struct Heard {
  std::mutex mutex;
  std::vector<NavState> navs;
  std::vector<std::thread::id> threads;
  std::size_t size() {
    std::lock_guard<std::mutex> lock(mutex);
    return navs.size();
  }
};

TEST(AgentBusLink, ListeningHearsItsHullOnTheDdsThreadAndCountsBadSamples) {
  Bus bus(kDomainListen);
  ASSERT_TRUE(bus.connected) << "the bus never matched";
  SimBusLink& sim = bus.sim;
  AgentBusLink& link = bus.link;

  Heard heard;
  link.listen([&](const NavState& n) {
    std::lock_guard<std::mutex> lock(heard.mutex);
    heard.navs.push_back(n);
    heard.threads.push_back(std::this_thread::get_id());
  });
  // Published from a thread of its own: in one process Fast DDS delivers on the writer's
  // thread, across processes on its receive thread; never on the thread that listens. Sent
  // until the first is heard (the reader's side of the match may come after the writer's),
  // then five more.
  int last = 0;
  std::thread publisher([&] {
    for (int extra = 0; extra < 5 && last < 1000;) {
      sim.publish_nav(0, nav_at(0.1 * ++last), 90.0);
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
      if (heard.size() > 0) ++extra;
    }
  });
  publisher.join();
  ASSERT_LT(last, 1000) << "no navigation was ever heard";
  const double newest_s = nav_at(0.1 * last).stamp_s;
  ASSERT_TRUE(eventually([&] {
    std::lock_guard<std::mutex> lock(heard.mutex);
    return !heard.navs.empty() && heard.navs.back().stamp_s == newest_s;
  })) << "the newest sample was never passed on";

  // A sample that fails the plausibility check, on the hull's own topic, and one keyed with
  // another hull's name: both counted, neither passed on.
  fdds::DataWriter* forger = bus.sim_p.writer(
      bus.sim_p.topic<convoy_idl::NavigationStatePubSubType>(navigation_topic("abe")),
      kRoleNavigation);
  ASSERT_NE(forger, nullptr);
  NavState wild = nav_at(newest_s + 0.1);
  wild.speed_mps = 500.0;
  convoy_idl::NavigationState w = nav_to_wire("abe", wild, 90.0);
  ASSERT_TRUE(forger->write(&w));
  convoy_idl::NavigationState other = nav_to_wire("ben", nav_at(newest_s + 0.2), 90.0);
  ASSERT_TRUE(forger->write(&other));
  ASSERT_TRUE(eventually([&] { return link.rejected() >= 2; }));
  link.stop_listening();

  std::lock_guard<std::mutex> lock(heard.mutex);
  for (std::size_t i = 0; i < heard.navs.size(); ++i) {
    EXPECT_LE(heard.navs[i].stamp_s, newest_s + 1e-9);
    EXPECT_NE(heard.threads[i], std::this_thread::get_id()) << "called on the caller's thread";
    if (i > 0) {
      EXPECT_GT(heard.navs[i].stamp_s, heard.navs[i - 1].stamp_s);
    }
  }
  EXPECT_EQ(link.rejected(), 2u);
}

TEST(AgentBusLink, NothingIsCalledOnceStoppedAndWaitingWorksAgain) {
  Bus bus(kDomainStop);
  ASSERT_TRUE(bus.connected) << "the bus never matched";
  SimBusLink& sim = bus.sim;
  AgentBusLink& link = bus.link;

  std::atomic<int> calls{0};
  std::atomic<bool> stopped{false};
  std::atomic<int> after_stop{0};
  link.listen([&](const NavState&) {
    ++calls;
    if (stopped) ++after_stop;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));  // a call in flight at stop
  });
  // Sent until heard (the match may be half made), a few more, then the stop while samples
  // keep coming.
  int last = 0;
  ASSERT_TRUE(eventually([&] {
    sim.publish_nav(0, nav_at(0.1 * ++last), 90.0);
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
    return calls > 0;
  }));
  for (int i = 0; i < 20; ++i) {
    sim.publish_nav(0, nav_at(0.1 * ++last), 90.0);
    if (i == 10) {
      link.stop_listening();
      stopped = true;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  std::this_thread::sleep_for(std::chrono::milliseconds(200));
  EXPECT_EQ(after_stop.load(), 0);

  // The samples that came after the stop wait for wait_nav(), newest first.
  const double newest_s = nav_at(0.1 * last).stamp_s;
  std::optional<NavState> got = link.wait_nav(1.0);
  for (int i = 0; got && got->stamp_s < newest_s && i < 20; ++i) got = link.wait_nav(0.5);
  ASSERT_TRUE(got.has_value());
  EXPECT_DOUBLE_EQ(got->stamp_s, newest_s);
}

TEST(SimBusLink, TheNewestValidCommandPerHullArrives) {
  Bus bus(kDomainCommands);
  ASSERT_TRUE(bus.connected) << "the bus never matched";
  SimBusLink& sim = bus.sim;
  AgentBusLink& link = bus.link;

  // Sent again until heard: the writer's side of the match may come after the reader's.
  std::vector<HullCommand> got;
  ASSERT_TRUE(eventually([&] {
    link.send(frontseat::ThrusterPair{20.0, 30.0}, 1.0);
    link.send(frontseat::ThrusterPair{40.0, 50.0}, 1.1);
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
    for (const HullCommand& c : sim.take_commands()) got.push_back(c);
    return !got.empty() && got.back().stamp_s == 1.1;
  }));
  EXPECT_EQ(got.back().index, 0u);
  EXPECT_DOUBLE_EQ(got.back().left_pct, 40.0);
  EXPECT_DOUBLE_EQ(got.back().right_pct, 50.0);
  EXPECT_EQ(sim.rejected(), 0u);
}

}  // namespace
}  // namespace convoy::dds
