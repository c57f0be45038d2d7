// The in-process network emulation between two participants of one process (loopback UDP,
// intra-process delivery off so that every sample crosses the decorated transport, a domain
// per test): a partition opens and closes on the sim clock, a seeded loss pattern is exact on
// the wire, delay lasts its sim time at the warp and keeps the order, a cap's throughput is
// its rate, and shared memory is refused.

#include "convoy/dds/network_emulation.h"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <thread>

#include <fastrtps/xmlparser/XMLProfileManager.h>

#include "convoy/dds/dds_fleet_port.h"
#include "convoy/dds/participant.h"
#include "convoy/dds/topics.h"
#include "convoy/network/loss_process.h"
#include "convoy/network/scenario_loader.h"

namespace convoy::dds {
namespace {

constexpr int kDomainPartition = 155;
constexpr int kDomainLoss = 156;
constexpr int kDomainDelay = 157;
constexpr int kDomainCap = 158;

double wall_s() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

// abe and ben, each with the same scenario, as two processes would be.
struct Pair {
  explicit Pair(int domain, const std::string& scenario_text, double warp = 1.0)
      : qos(QosLibrary::load(DdsOptions{}, all_roles())),
        net_abe(network::parse_scenario(scenario_text, "test.pbtxt"), "abe"),
        net_ben(network::parse_scenario(scenario_text, "test.pbtxt"), "ben") {
    eprosima::fastrtps::LibrarySettingsAttributes settings;
    settings.intraprocess_delivery = eprosima::fastrtps::INTRAPROCESS_OFF;
    eprosima::fastrtps::xmlparser::XMLProfileManager::library_settings(settings);
    set_clock(0.0, warp);
    abe = std::make_unique<Participant>(qos, domain, "agent_abe", nullptr, &net_abe);
    ben = std::make_unique<Participant>(qos, domain, "agent_ben", nullptr, &net_ben);
    port_abe = std::make_unique<DdsFleetPort>(*abe, "abe", FleetEndpoint::kVehicle);
    port_ben = std::make_unique<DdsFleetPort>(*ben, "ben", FleetEndpoint::kVehicle);
  }
  void set_clock(double sim_s, double warp) {
    net_abe.set_clock(sim_s, warp);
    net_ben.set_clock(sim_s, warp);
  }
  void report(double stamp_s) {
    port_abe->publish(fleet::NodeReport{"abe", 1.0, 2.0, 90.0, 1.2, stamp_s, fleet::Role::kLeader});
  }
  // Node reports ben takes within timeout_s (their stamps).
  std::vector<double> reports_at_ben(double timeout_s, std::size_t want = 1000000) {
    std::vector<double> stamps;
    const double until = wall_s() + timeout_s;
    while (wall_s() < until && stamps.size() < want) {
      port_ben->wait_for_data(0.005);
      for (const auto& m : port_ben->take_inbox()) {
        if (const auto* r = std::get_if<fleet::NodeReport>(&m)) stamps.push_back(r->stamp_s);
      }
    }
    return stamps;
  }

  QosLibrary qos;
  NetworkEmulation net_abe;
  NetworkEmulation net_ben;
  std::unique_ptr<Participant> abe;
  std::unique_ptr<Participant> ben;
  std::unique_ptr<DdsFleetPort> port_abe;
  std::unique_ptr<DdsFleetPort> port_ben;
};

// Publishes a report every period_s until `samples` are out or ben heard one; true if heard.
bool first_contact(Pair& p, double timeout_s) {
  const double until = wall_s() + timeout_s;
  while (wall_s() < until) {
    p.report(wall_s());
    if (!p.reports_at_ben(0.05, 1).empty()) return true;
  }
  return false;
}

TEST(NetworkEmulation, APartitionOpensAndClosesOnTheSimClock) {
  Pair p(kDomainPartition,
         R"(phase { at_s: 0 for_s: 100 link { from: "abe" both_ways: true cut: true } })");
  EXPECT_FALSE(first_contact(p, 2.0));
  EXPECT_GT(p.net_ben.counters().cut, 0u);
  EXPECT_LE(p.port_abe->matched_point_readers(), 1);  // its own reader only: no discovery
  p.set_clock(100.0, 1.0);                            // the phase is over
  EXPECT_TRUE(first_contact(p, 10.0));
  p.set_clock(50.0, 1.0);  // back inside: cut again
  p.reports_at_ben(0.2);
  for (int i = 0; i < 20; ++i) p.report(wall_s());
  EXPECT_TRUE(p.reports_at_ben(0.5).empty());
}

TEST(NetworkEmulation, ASeededLossPatternIsExactOnTheWire) {
  const char* text = "seed: 77 phase { link { from: \"abe\" to: \"ben\" loss: 0.3 } }";
  Pair p(kDomainLoss, text);
  ASSERT_TRUE(first_contact(p, 20.0));
  p.reports_at_ben(0.3);
  const std::size_t sent = 600;
  std::size_t got = 0;
  for (std::size_t i = 0; i < sent; ++i) {
    p.report(1e6 + static_cast<double>(i));
    for (double s : p.reports_at_ben(0.004)) got += s >= 1e6 ? 1 : 0;
  }
  for (double s : p.reports_at_ben(0.5)) got += s >= 1e6 ? 1 : 0;
  const double share = static_cast<double>(got) / sent;
  EXPECT_GT(share, 0.62);
  EXPECT_LT(share, 0.78);
  // Every datagram abe -> ben drew from that link's seeded stream, in arrival order: the count
  // lost is exactly what the seed gives for that many draws.
  const auto links = p.net_ben.link_counters();
  const network::LinkCounters& c = links.at("abe");
  const network::Scenario s = network::parse_scenario(text, "test.pbtxt");
  network::LossProcess expected(s.phases[0].rules[0].loss,
                                network::link_seed(77, 0, 0, "abe", "ben", 1));
  std::uint64_t lost = 0;
  for (std::uint64_t i = 0; i < c.received; ++i) lost += expected.lose() ? 1 : 0;
  EXPECT_EQ(c.lost, lost);
  EXPECT_GT(c.received, sent);
  // ben -> abe is not covered.
  EXPECT_EQ(p.net_abe.link_counters().at("ben").lost, 0u);
}

TEST(NetworkEmulation, DelayLastsItsSimTimeAtTheWarpAndKeepsTheOrder) {
  Pair p(kDomainDelay, "phase { link { delay_ms: 1000 jitter_ms: 200 } }", 10.0);  // 100 ms wall
  ASSERT_TRUE(first_contact(p, 20.0));
  p.reports_at_ben(0.5);
  std::vector<double> arrivals;
  std::vector<double> stamps;
  const auto take = [&] {
    for (double s : p.reports_at_ben(0.002)) {
      stamps.push_back(s);
      arrivals.push_back(wall_s());
    }
  };
  for (int i = 0; i < 40; ++i) {  // a report every 10 ms, taken as they come
    p.report(wall_s());
    for (int k = 0; k < 5; ++k) take();
  }
  const double before = wall_s();
  while (wall_s() < before + 1.0 && stamps.size() < 40) take();
  ASSERT_GE(stamps.size(), 35u);  // best effort, depth 1: a rare overwrite is allowed
  for (std::size_t i = 0; i < stamps.size(); ++i) {
    const double latency_s = arrivals[i] - stamps[i];
    EXPECT_GE(latency_s, 0.079) << i;  // 800 ms of sim at warp 10, less the 2 ms poll
    EXPECT_LT(latency_s, 0.2) << i;
    if (i > 0) {
      EXPECT_GT(stamps[i], stamps[i - 1]) << "order kept";
    }
  }
}

TEST(NetworkEmulation, ACapsThroughputIsItsRateWithinFivePercent) {
  // 64 kbit/s of sim time at warp 2: 16 000 B per wall second.
  Pair p(kDomainCap, "phase { link { from: \"abe\" cap { kbit_per_s: 64 queue_ms: 400 } } }", 2.0);
  ASSERT_TRUE(first_contact(p, 40.0));  // discovery itself waits for the cap
  std::atomic<bool> stop{false};
  std::thread offer([&] {  // ~60 kB/s offered: far above the cap
    while (!stop) {
      p.report(wall_s());
      std::this_thread::sleep_for(std::chrono::microseconds(2000));
    }
  });
  // Intra-process delivery is off, so abe's own reader gets a copy over the network too: the
  // cap's throughput is what both receive from abe.
  const auto from_abe = [&p] {
    return p.net_ben.link_counters().at("abe").received_bytes +
           p.net_abe.link_counters().at("abe").received_bytes;
  };
  p.reports_at_ben(1.0);
  const auto c0 = from_abe();
  const double t0 = wall_s();
  p.reports_at_ben(3.0);
  const auto c1 = from_abe();
  const double t1 = wall_s();
  stop = true;
  offer.join();
  const double rate = static_cast<double>(c1 - c0) / (t1 - t0);
  EXPECT_NEAR(rate, 16000.0, 800.0);
  const EmulationCounters sent = p.net_abe.counters();
  EXPECT_GT(sent.cap_dropped, 0u);
  EXPECT_GT(sent.shaped, 0u);
  EXPECT_EQ(sent.send_errors, 0u);
}

TEST(NetworkEmulation, RefusesSharedMemory) {
  DdsOptions o;
  o.participant_profile = "convoy_participant_shm";
  const QosLibrary qos = QosLibrary::load(o, all_roles());
  NetworkEmulation net(network::parse_scenario("phase { link { loss: 0.1 } }", "t"), "abe");
  try {
    Participant p(qos, 159, "agent_abe", nullptr, &net);
    FAIL() << "created";
  } catch (const DdsError& e) {
    EXPECT_NE(std::string(e.what()).find("shared-memory"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace convoy::dds
