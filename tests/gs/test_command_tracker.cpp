// Command tracking (command_tracker.h) against real agents on the in-memory bus: why a command
// sent once is not enough on a radio that drops, and that re-sending one id until every
// vehicle acknowledges it gets every vehicle to act on it.
#include "convoy/gs/command_tracker.h"

#include <gtest/gtest.h>

#include <memory>
#include <set>
#include <string>
#include <vector>

#include "convoy/agent/agent.h"
#include "convoy/fleet/memory_bus.h"

namespace convoy::gs {
namespace {

const std::vector<std::string> kNames = {"abe", "ben", "cal", "deb", "eve"};

// Five idle agents and a ground station on one bus that drops half of all messages (each
// recipient draws on its own), on a 0.1 s control period.
struct LossyFleet {
  fleet::MemoryBus bus;
  std::vector<std::unique_ptr<agent::Agent>> agents;
  fleet::FleetPort& gs;
  std::set<std::string> dead;
  double t = 0.0;
  explicit LossyFleet(double drop, std::uint64_t seed)
      : bus(comms(drop), seed), gs(connect_all()) {}
  static fleet::CommsParams comms(double drop) {
    fleet::CommsParams c;
    c.drop_fraction = drop;
    return c;
  }
  fleet::FleetPort& connect_all() {
    for (const std::string& n : kNames) {
      agent::AgentParams p;
      p.name = n;
      p.waypoint.points = {{0.0, 50.0}};
      agents.push_back(std::make_unique<agent::Agent>(p, bus.connect(n)));
    }
    return bus.connect("gs");
  }
  // Runs the fleet for `seconds`; the tracker (if any) sees what the ground station hears and
  // sends when it is due, on the sim clock.
  void run(double seconds, CommandTracker* tracker = nullptr) {
    for (const double end = t + seconds; t < end; t += 0.1) {
      if (tracker != nullptr && tracker->send_due(t)) gs.publish(tracker->command());
      bus.advance_to(t);
      for (const auto& m : gs.take_inbox()) {
        if (tracker != nullptr) tracker->update(m);
      }
      for (const auto& a : agents) {
        if (dead.count(a->name()) != 0) continue;
        agent::NavInput nav;
        nav.stamp_s = t;
        a->tick(t, nav);
      }
    }
  }
  int halted() const {
    int n = 0;
    for (const auto& a : agents) n += a->snapshot().halted ? 1 : 0;
    return n;
  }
};

fleet::GroundCommand command(fleet::GroundCommandKind kind, std::uint32_t id) {
  fleet::GroundCommand c;
  c.kind = kind;
  c.command_id = id;
  return c;
}

const std::set<std::string> kAll(kNames.begin(), kNames.end());

// How halt/resume used to go: one copy of each command, and nobody said whether it arrived.
// On a lossy radio the resume misses some vehicles, and nothing ever repeats it: they stay
// halted for good while the rest of the fleet drives on.
TEST(CommandTracker, AResumeSentOnceOverALossyRadioLeavesVehiclesHaltedForGood) {
  LossyFleet fleet(0.5, 3);
  CommandTracker halt(command(fleet::GroundCommandKind::kHalt, 1), kAll);
  fleet.run(10.0, &halt);
  ASSERT_EQ(fleet.halted(), 5);
  fleet.gs.publish(command(fleet::GroundCommandKind::kResume, 2));
  fleet.run(60.0);
  EXPECT_GT(fleet.halted(), 0);
}

TEST(CommandTracker, ReSendingOneIdUntilEveryoneAcknowledgesReachesTheWholeFleet) {
  LossyFleet fleet(0.5, 3);
  CommandTracker halt(command(fleet::GroundCommandKind::kHalt, 1), kAll);
  fleet.run(10.0, &halt);
  EXPECT_TRUE(halt.complete());
  EXPECT_EQ(fleet.halted(), 5);
  CommandTracker resume(command(fleet::GroundCommandKind::kResume, 2), kAll);
  fleet.run(10.0, &resume);
  EXPECT_TRUE(resume.complete());
  EXPECT_GT(resume.sends(), 1);  // one copy was not enough
  EXPECT_EQ(fleet.halted(), 0);
  EXPECT_EQ(resume.acknowledged(), kAll);
  EXPECT_TRUE(resume.missing().empty());
  for (const auto& a : fleet.agents) EXPECT_EQ(a->snapshot().last_command_id, 2u) << a->name();
}

TEST(CommandTracker, AVehicleThatNeverAnswersIsNamedAndTheOthersStillAct) {
  LossyFleet fleet(0.0, 1);
  fleet.dead.insert("eve");
  CommandTracker halt(command(fleet::GroundCommandKind::kHalt, 5), kAll);
  fleet.run(5.0, &halt);
  EXPECT_FALSE(halt.complete());
  EXPECT_EQ(halt.missing(), (std::vector<std::string>{"eve"}));
  EXPECT_EQ(halt.acknowledged().size(), 4u);
  EXPECT_EQ(fleet.halted(), 4);
}

TEST(CommandTracker, OnlyTheExpectedVehiclesStatusWithThisIdCounts) {
  CommandTracker t(command(fleet::GroundCommandKind::kReturn, 9), {"ben"});
  fleet::ConvoyStatus s;
  s.vehicle = "ben";
  s.last_command_id = 8;  // an older command
  t.update(s);
  EXPECT_FALSE(t.complete());
  s.vehicle = "cal";  // not asked
  s.last_command_id = 9;
  t.update(s);
  EXPECT_FALSE(t.complete());
  t.update(fleet::NodeReport{});
  s.vehicle = "ben";
  t.update(s);
  EXPECT_TRUE(t.complete());
  EXPECT_EQ(t.acknowledged(), (std::set<std::string>{"ben"}));
}

TEST(CommandTracker, SendsAtOnceThenEveryPeriodUntilComplete) {
  CommandTracker t(command(fleet::GroundCommandKind::kHalt, 3), {"abe"}, 0.5);
  EXPECT_TRUE(t.send_due(10.0));
  EXPECT_FALSE(t.send_due(10.2));
  EXPECT_FALSE(t.send_due(10.49));
  EXPECT_TRUE(t.send_due(10.5));
  EXPECT_EQ(t.sends(), 2);
  fleet::ConvoyStatus s;
  s.vehicle = "abe";
  s.last_command_id = 3;
  t.update(s);
  EXPECT_FALSE(t.send_due(20.0));
}

TEST(CommandTracker, NewIdsAreNonZeroAndDiffer) {
  std::set<std::uint32_t> ids;
  for (int i = 0; i < 100; ++i) {
    const std::uint32_t id = new_command_id();
    EXPECT_NE(id, 0u);
    ids.insert(id);
  }
  EXPECT_GT(ids.size(), 95u);
}

}  // namespace
}  // namespace convoy::gs
