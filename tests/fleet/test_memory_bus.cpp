#include "convoy/fleet/memory_bus.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "convoy/common/validation.h"

namespace convoy::fleet {
namespace {

TrajectoryPoint tp(std::uint64_t seq) {
  TrajectoryPoint p;
  p.seq = seq;
  return p;
}

PositionFn at(double x, double y) {
  return [x, y]() { return std::optional<std::pair<double, double>>({x, y}); };
}

std::vector<std::uint64_t> seqs(const std::vector<FleetMessage>& inbox) {
  std::vector<std::uint64_t> out;
  for (const auto& m : inbox) out.push_back(std::get<TrajectoryPoint>(m).seq);
  return out;
}

TEST(MemoryBus, DeliversOnlyAfterAdvance) {
  MemoryBus bus(CommsParams{}, 1);
  FleetPort& a = bus.connect("a");
  FleetPort& b = bus.connect("b");
  a.publish(tp(1));
  EXPECT_TRUE(b.take_inbox().empty());
  bus.advance_to(0.0);
  EXPECT_EQ(seqs(b.take_inbox()), (std::vector<std::uint64_t>{1}));
  EXPECT_TRUE(b.take_inbox().empty());  // taken
  EXPECT_EQ(bus.counters().sent, 1u);
  EXPECT_EQ(bus.counters().delivered, 1u);
}

TEST(MemoryBus, SenderDoesNotReceiveItsOwnMessages) {
  MemoryBus bus(CommsParams{}, 1);
  FleetPort& a = bus.connect("a");
  FleetPort& b = bus.connect("b");
  FleetPort& c = bus.connect("c");
  a.publish(tp(1));
  b.publish(tp(2));
  bus.advance_to(0.0);
  EXPECT_EQ(seqs(a.take_inbox()), (std::vector<std::uint64_t>{2}));
  EXPECT_EQ(seqs(b.take_inbox()), (std::vector<std::uint64_t>{1}));
  EXPECT_EQ(seqs(c.take_inbox()), (std::vector<std::uint64_t>{1, 2}));
  EXPECT_EQ(bus.counters().sent, 2u);
  EXPECT_EQ(bus.counters().delivered, 4u);
}

TEST(MemoryBus, LatencyDelaysDeliveryExactly) {
  CommsParams p;
  p.latency_s = 0.5;
  MemoryBus bus(p, 1);
  FleetPort& a = bus.connect("a");
  FleetPort& b = bus.connect("b");
  bus.advance_to(2.0);
  a.publish(tp(1));  // sent at 2.0, due at 2.5
  bus.advance_to(2.25);
  EXPECT_TRUE(b.take_inbox().empty());
  bus.advance_to(2.5 - 1e-9);
  EXPECT_TRUE(b.take_inbox().empty());
  bus.advance_to(2.5);
  EXPECT_EQ(seqs(b.take_inbox()), (std::vector<std::uint64_t>{1}));
}

TEST(MemoryBus, ClockDoesNotRunBackwards) {
  CommsParams p;
  p.latency_s = 1.0;
  MemoryBus bus(p, 1);
  FleetPort& a = bus.connect("a");
  FleetPort& b = bus.connect("b");
  bus.advance_to(5.0);
  bus.advance_to(1.0);  // ignored: the bus stays at 5
  a.publish(tp(1));     // due at 6, not 2
  bus.advance_to(2.0);
  EXPECT_TRUE(b.take_inbox().empty());
  bus.advance_to(5.999);
  EXPECT_TRUE(b.take_inbox().empty());
  bus.advance_to(6.0);
  EXPECT_EQ(b.take_inbox().size(), 1u);
}

TEST(MemoryBus, DeliveryOrderIsDeliveryTimeThenSendOrder) {
  CommsParams p;
  p.latency_s = 0.5;
  MemoryBus bus(p, 1);
  FleetPort& a = bus.connect("a");
  FleetPort& b = bus.connect("b");
  a.publish(tp(1));
  a.publish(tp(2));
  bus.advance_to(0.25);
  a.publish(tp(3));
  bus.advance_to(0.5);
  EXPECT_EQ(seqs(b.take_inbox()), (std::vector<std::uint64_t>{1, 2}));
  bus.advance_to(10.0);
  EXPECT_EQ(seqs(b.take_inbox()), (std::vector<std::uint64_t>{3}));
}

TEST(MemoryBus, DropFractionDropsThatShare) {
  CommsParams p;
  p.drop_fraction = 0.3;
  MemoryBus bus(p, 12345);
  FleetPort& a = bus.connect("a");
  FleetPort& b = bus.connect("b");
  constexpr int kN = 20000;
  for (int i = 0; i < kN; ++i) a.publish(tp(static_cast<std::uint64_t>(i)));
  bus.advance_to(0.0);
  const double delivered = static_cast<double>(b.take_inbox().size());
  EXPECT_NEAR(1.0 - delivered / kN, 0.3, 0.015);
  EXPECT_EQ(bus.counters().dropped + bus.counters().delivered, static_cast<std::uint64_t>(kN));
  EXPECT_EQ(bus.counters().delivered, static_cast<std::uint64_t>(delivered));
}

TEST(MemoryBus, CriticalRangeIsLossless) {
  CommsParams p;
  p.drop_fraction = 0.5;
  p.critical_range_m = 30.0;
  MemoryBus bus(p, 7);
  FleetPort& a = bus.connect("a", at(0.0, 0.0));
  FleetPort& near = bus.connect("near", at(18.0, 24.0));  // 30 m: on the critical range
  FleetPort& far = bus.connect("far", at(100.0, 0.0));
  constexpr int kN = 2000;
  for (int i = 0; i < kN; ++i) a.publish(tp(static_cast<std::uint64_t>(i)));
  bus.advance_to(0.0);
  EXPECT_EQ(near.take_inbox().size(), static_cast<std::size_t>(kN));
  const std::size_t far_count = far.take_inbox().size();
  EXPECT_NEAR(static_cast<double>(far_count) / kN, 0.5, 0.05);
  EXPECT_EQ(bus.counters().dropped, kN - far_count);
}

TEST(MemoryBus, RangeBlocksFarEndpointsAndCountsThem) {
  CommsParams p;
  p.range_m = 50.0;
  MemoryBus bus(p, 1);
  double far_x = 60.0;
  FleetPort& a = bus.connect("a", at(0.0, 0.0));
  FleetPort& edge = bus.connect("edge", at(30.0, 40.0));  // 50 m: not beyond the range
  FleetPort& far = bus.connect("far", [&far_x]() {
    return std::optional<std::pair<double, double>>({far_x, 0.0});
  });
  for (std::uint64_t i = 0; i < 10; ++i) a.publish(tp(i));
  bus.advance_to(0.0);
  EXPECT_EQ(edge.take_inbox().size(), 10u);
  EXPECT_TRUE(far.take_inbox().empty());
  EXPECT_EQ(bus.counters().out_of_range, 10u);
  EXPECT_EQ(bus.counters().delivered, 10u);
  EXPECT_EQ(bus.counters().dropped, 0u);
  // The range is evaluated at send time: once the endpoint moves in, it hears.
  far_x = 45.0;
  a.publish(tp(10));
  bus.advance_to(0.0);
  EXPECT_EQ(seqs(far.take_inbox()), (std::vector<std::uint64_t>{10}));
  EXPECT_EQ(bus.counters().out_of_range, 10u);
}

TEST(MemoryBus, EndpointWithoutPositionIsNeverRangeLimited) {
  CommsParams p;
  p.range_m = 50.0;
  MemoryBus bus(p, 1);
  FleetPort& far = bus.connect("far", at(1.0e6, 0.0));
  FleetPort& shore = bus.connect("shore");
  FleetPort& blind =
      bus.connect("blind", []() { return std::optional<std::pair<double, double>>(); });
  far.publish(tp(1));
  shore.publish(tp(2));
  bus.advance_to(0.0);
  EXPECT_EQ(seqs(shore.take_inbox()), (std::vector<std::uint64_t>{1}));
  EXPECT_EQ(seqs(blind.take_inbox()), (std::vector<std::uint64_t>{1, 2}));
  EXPECT_EQ(seqs(far.take_inbox()), (std::vector<std::uint64_t>{2}));
  EXPECT_EQ(bus.counters().out_of_range, 0u);
}

std::vector<std::vector<std::uint64_t>> run_lossy(std::uint64_t seed) {
  CommsParams p;
  p.drop_fraction = 0.4;
  p.latency_s = 0.1;
  MemoryBus bus(p, seed);
  std::vector<FleetPort*> ports = {&bus.connect("a"), &bus.connect("b"), &bus.connect("c")};
  std::vector<std::vector<std::uint64_t>> got(ports.size());
  for (int step = 0; step < 300; ++step) {
    ports[static_cast<std::size_t>(step % 3)]->publish(tp(static_cast<std::uint64_t>(step)));
    bus.advance_to(0.05 * step);
    for (std::size_t i = 0; i < ports.size(); ++i) {
      for (std::uint64_t s : seqs(ports[i]->take_inbox())) got[i].push_back(s);
    }
  }
  return got;
}

TEST(MemoryBus, SameSeedDeliversIdenticalSequences) {
  const auto first = run_lossy(99);
  const auto second = run_lossy(99);
  EXPECT_EQ(first, second);
  EXPECT_GT(first[0].size(), 50u);
  EXPECT_NE(first, run_lossy(100));
}

TEST(MemoryBus, CountersByKindNameTheKinds) {
  MemoryBus bus(CommsParams{}, 1);
  FleetPort& a = bus.connect("a");
  FleetPort& b = bus.connect("b");
  FleetPort& c = bus.connect("c");
  a.publish(tp(1));
  a.publish(Bid{3, "a", 12.5, 0.0});
  b.publish(Bid{3, "b", 10.0, 0.0});
  NodeReport report;
  report.vehicle = "c";
  report.role = Role::kIdle;
  c.publish(report);
  bus.advance_to(0.0);
  const auto& k = bus.counters_by_kind();
  ASSERT_EQ(k.size(), 3u);
  ASSERT_EQ(k.count("trajectory_point"), 1u);
  ASSERT_EQ(k.count("bid"), 1u);
  ASSERT_EQ(k.count("node_report"), 1u);
  EXPECT_EQ(k.at("trajectory_point").sent, 1u);
  EXPECT_EQ(k.at("trajectory_point").delivered, 2u);
  EXPECT_EQ(k.at("bid").sent, 2u);
  EXPECT_EQ(k.at("bid").delivered, 4u);
  EXPECT_EQ(k.at("node_report").delivered, 2u);
  EXPECT_EQ(k.at("trajectory_point").bytes_estimate, 2 * estimated_wire_bytes(tp(1)));
  std::uint64_t bytes = 0;
  for (const auto& [name, counters] : k) bytes += counters.bytes_estimate;
  EXPECT_EQ(bytes, bus.counters().bytes_estimate);
  EXPECT_EQ(bus.counters().sent, 4u);
  EXPECT_EQ(bus.counters().delivered, 8u);
}

TEST(MemoryBus, RejectsADropFractionOfOne) {
  CommsParams p;
  p.drop_fraction = 1.0;
  EXPECT_THROW(MemoryBus(p, 1), ConfigError);
}

// The link model sees each message on each link by name and decides its fate there: dropped
// (counted), delayed (on top of the comms latency) or delivered twice.
TEST(MemoryBus, LinkModelDropsDelaysAndDuplicatesPerLink) {
  CommsParams params;
  params.latency_s = 0.5;
  MemoryBus bus(params, 1);
  FleetPort& a = bus.connect("a");
  FleetPort& b = bus.connect("b");
  FleetPort& c = bus.connect("c");
  std::vector<std::string> seen;
  bus.set_link_model(
      [&seen](const std::string& from, const std::string& to, std::size_t bytes, double now_s) {
        seen.push_back(from + ">" + to);
        EXPECT_GT(bytes, 0u);
        LinkFate fate;
        fate.deliver_s = now_s;
        if (to == "b") fate.copies = 0;        // a cut link
        if (to == "c") fate.deliver_s += 1.0;  // one that delays
        if (from == "b") fate.copies = 2;      // one that duplicates
        return fate;
      });
  bus.advance_to(2.0);
  a.publish(tp(1));
  b.publish(tp(2));
  EXPECT_EQ(seen, (std::vector<std::string>{"a>b", "a>c", "b>a", "b>c"}));
  EXPECT_EQ(bus.counters().link_dropped, 1u);
  bus.advance_to(2.5);  // the comms latency only: b's two copies reach a
  EXPECT_EQ(seqs(a.take_inbox()), (std::vector<std::uint64_t>{2, 2}));
  EXPECT_TRUE(c.take_inbox().empty());
  bus.advance_to(3.5);  // latency + the link's delay
  EXPECT_EQ(seqs(c.take_inbox()), (std::vector<std::uint64_t>{1, 2, 2}));
  EXPECT_TRUE(b.take_inbox().empty());
}

}  // namespace
}  // namespace convoy::fleet
