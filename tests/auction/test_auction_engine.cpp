// Recursive auctions over the in-memory bus: every vehicle computes the same order.
#include "convoy/auction/auction_engine.h"

#include <gtest/gtest.h>

#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "convoy/auction/dubins_bid.h"
#include "convoy/fleet/memory_bus.h"

namespace convoy::auction {
namespace {

struct Vehicle {
  std::string name;
  Pose pose;
  fleet::FleetPort* port = nullptr;
  std::unique_ptr<AuctionEngine> engine;
  std::optional<Assignment> won;
};

struct LateVehicle {
  std::string name;
  Pose pose;
  double start_s = 0.0;
};

// Runs the auctions for `poses` with a waypoint task to (0, 0); returns the vehicles. A `late`
// vehicle joins the radio at its start time.
std::vector<Vehicle> run(const std::map<std::string, Pose>& poses, double drop_fraction = 0.0,
                         const AuctionParams& params = AuctionParams{},
                         const std::optional<LateVehicle>& late = std::nullopt,
                         double duration_s = 30.0) {
  fleet::CommsParams comms;
  comms.drop_fraction = drop_fraction;
  comms.critical_range_m = 0.0;
  static std::unique_ptr<fleet::MemoryBus> bus;
  bus = std::make_unique<fleet::MemoryBus>(comms, 7);
  std::vector<Vehicle> vehicles;
  for (const auto& [name, pose] : poses) {
    Vehicle v;
    v.name = name;
    v.pose = pose;
    v.port = &bus->connect(name);
    v.engine = std::make_unique<AuctionEngine>(name, params);
    vehicles.push_back(std::move(v));
  }
  vehicles.reserve(vehicles.size() + 1);
  fleet::FleetPort& gs = bus->connect("gs");
  fleet::Task task;
  task.task_id = 1;
  task.issuer = "gs";
  task.points = {{0.0, 0.0}, {100.0, 0.0}};
  const int steps = static_cast<int>(duration_s * 10.0);
  for (int step = 0; step <= steps; ++step) {
    const double t = 0.1 * step;
    if (late && step == static_cast<int>(late->start_s * 10.0)) {
      Vehicle v;
      v.name = late->name;
      v.pose = late->pose;
      v.port = &bus->connect(late->name);
      v.engine = std::make_unique<AuctionEngine>(late->name, params);
      vehicles.push_back(std::move(v));
    }
    if (step % 5 == 0 && t <= 2.0) {
      task.posted_s = 0.0;
      gs.publish(task);
    }
    bus->advance_to(t);
    gs.take_inbox();
    for (Vehicle& v : vehicles) {
      for (const fleet::FleetMessage& m : v.port->take_inbox()) {
        if (const auto* tk = std::get_if<fleet::Task>(&m)) v.engine->on_task(*tk);
        if (const auto* b = std::get_if<fleet::Bid>(&m)) v.engine->on_bid(*b);
      }
      AuctionEngine::Step s = v.engine->tick(t, v.pose);
      for (const fleet::FleetMessage& m : s.to_send) v.port->publish(m);
      if (s.won) v.won = s.won;
    }
  }
  return vehicles;
}

TEST(AuctionEngine, LowestDubinsBidLeadsAndTheChainFollowsDistance) {
  // a: 10 m north of the point, facing it; b: 20 m east facing away; c: 30 m south facing it.
  const auto vehicles =
      run({{"a", {0.0, 10.0, 180.0}}, {"b", {20.0, 0.0, 90.0}}, {"c", {0.0, -30.0, 0.0}}});
  const std::vector<std::string> expected_chain = {"a", "b", "c"};
  for (const Vehicle& v : vehicles) {
    ASSERT_TRUE(v.won.has_value()) << v.name;
    EXPECT_EQ(v.engine->chain(), expected_chain) << v.name;
    EXPECT_TRUE(v.engine->formation_complete()) << v.name;
  }
  EXPECT_TRUE(vehicles[0].won->leader);
  EXPECT_EQ(vehicles[1].won->target, "a");
  EXPECT_EQ(vehicles[1].won->rank, 1);
  EXPECT_EQ(vehicles[2].won->target, "b");
  EXPECT_EQ(vehicles[2].won->rank, 2);
  EXPECT_EQ(vehicles[0].engine->follower(), "b");
  EXPECT_EQ(vehicles[1].engine->follower(), "c");
  EXPECT_FALSE(vehicles[2].engine->follower().has_value());
}

TEST(AuctionEngine, DubinsNotEuclideanDecides) {
  // a is nearer (8 m) but faces away; b is 12 m off and faces the point: b's bid is lower.
  const double bid_a = dubins_bid(0.0, 8.0, 0.0, 0.0, 0.0, 5.0).cost_m;
  const double bid_b = dubins_bid(12.0, 0.0, 270.0, 0.0, 0.0, 5.0).cost_m;
  ASSERT_GT(bid_a, bid_b);
  const auto vehicles = run({{"a", {0.0, 8.0, 0.0}}, {"b", {12.0, 0.0, 270.0}}});
  EXPECT_EQ(vehicles[0].engine->chain(), (std::vector<std::string>{"b", "a"}));
}

TEST(AuctionEngine, TiesBreakByName) {
  // Mirror-image poses give equal bids: the alphabetically first name wins.
  const auto vehicles = run({{"zed", {10.0, 0.0, 270.0}}, {"amy", {-10.0, 0.0, 90.0}}});
  EXPECT_EQ(vehicles[0].engine->chain().front(), "amy");
  EXPECT_EQ(vehicles[1].engine->chain().front(), "amy");
}

TEST(AuctionEngine, RebidsSurviveALossyRadio) {
  const auto vehicles = run({{"a", {0.0, 10.0, 180.0}},
                             {"b", {20.0, 0.0, 90.0}},
                             {"c", {0.0, -30.0, 0.0}},
                             {"d", {-40.0, 0.0, 90.0}}},
                            0.3);
  const auto& chain = vehicles[0].engine->chain();
  EXPECT_EQ(chain.size(), 4u);
  for (const Vehicle& v : vehicles) EXPECT_EQ(v.engine->chain(), chain) << v.name;
}

TEST(AuctionEngine, ALostVehicleLeavesTheChainForGood) {
  auto vehicles =
      run({{"a", {0.0, 10.0, 180.0}}, {"b", {20.0, 0.0, 90.0}}, {"c", {0.0, -30.0, 0.0}}});
  AuctionEngine& c = *vehicles[2].engine;
  ASSERT_EQ(c.chain(), (std::vector<std::string>{"a", "b", "c"}));
  EXPECT_EQ(c.target_of("c"), "b");
  c.remove_vehicle("b");
  EXPECT_EQ(c.chain(), (std::vector<std::string>{"a", "c"}));
  EXPECT_EQ(c.target_of("c"), "a");  // the one behind follows the one ahead
  EXPECT_EQ(c.rank_of("c"), 1);
  EXPECT_EQ(c.rank_of("b"), -1);
  EXPECT_EQ(c.target_of("a"), "");  // the leader follows nobody
  fleet::Task old;                  // a stale task still naming b does not bring it back
  old.task_id = 99;
  old.kind = fleet::TaskKind::kConvoy;
  old.chain = {"a", "b", "c"};
  c.on_task(old);
  EXPECT_EQ(c.chain(), (std::vector<std::string>{"a", "c"}));
  c.remove_vehicle("c");  // never itself
  EXPECT_EQ(c.chain().size(), 2u);
}

TEST(AuctionEngine, ARestoredVehicleComesBackOnlyThroughANewerTask) {
  auto vehicles =
      run({{"a", {0.0, 10.0, 180.0}}, {"b", {20.0, 0.0, 90.0}}, {"c", {0.0, -30.0, 0.0}}});
  AuctionEngine& c = *vehicles[2].engine;
  ASSERT_EQ(c.chain(), (std::vector<std::string>{"a", "b", "c"}));
  c.remove_vehicle("b");
  c.restore_vehicle("b");  // heard again
  fleet::Task old;         // what was posted before: b's old place, gone
  old.task_id = 2;
  old.kind = fleet::TaskKind::kConvoy;
  old.chain = {"a", "b", "c"};
  c.on_task(old);
  EXPECT_EQ(c.chain(), (std::vector<std::string>{"a", "c"}));
  fleet::Task newer = old;  // b won a newer auction, at the tail
  newer.task_id = 50;
  newer.chain = {"a", "c", "b"};
  c.on_task(newer);
  EXPECT_EQ(c.chain(), (std::vector<std::string>{"a", "c", "b"}));
  c.restore_vehicle("c");  // never itself, and a vehicle never removed: no effect
  c.restore_vehicle("a");
  EXPECT_EQ(c.chain(), (std::vector<std::string>{"a", "c", "b"}));
}

TEST(AuctionEngine, TheTailReopensTheConvoyForALateVehicle) {
  AuctionParams p;
  p.reopen_period_s = 5.0;
  const auto vehicles = run({{"a", {0.0, 10.0, 180.0}}, {"b", {20.0, 0.0, 90.0}}}, 0.0, p,
                            LateVehicle{"late", {30.0, 30.0, 0.0}, 12.0}, 40.0);
  ASSERT_EQ(vehicles.size(), 3u);
  for (const Vehicle& v : vehicles) {
    EXPECT_EQ(v.engine->chain(), (std::vector<std::string>{"a", "b", "late"})) << v.name;
  }
  ASSERT_TRUE(vehicles[2].won.has_value());
  EXPECT_EQ(vehicles[2].won->target, "b");
  EXPECT_EQ(vehicles[2].won->rank, 2);
  EXPECT_EQ(vehicles[2].won->task.points.size(), 2u);  // the route travels with the task
}

TEST(AuctionEngine, WithoutReopeningALateVehicleStaysOut) {
  AuctionParams p;
  p.reopen_period_s = 0.0;
  const auto vehicles = run({{"a", {0.0, 10.0, 180.0}}, {"b", {20.0, 0.0, 90.0}}}, 0.0, p,
                            LateVehicle{"late", {30.0, 30.0, 0.0}, 12.0}, 40.0);
  EXPECT_FALSE(vehicles[2].won.has_value());
  EXPECT_EQ(vehicles[0].engine->chain().size(), 2u);
}

TEST(AuctionEngine, TwoClaimsOfOnePlaceKeepTheFirstNameAndTheOtherWithdraws) {
  // b and c both think they won the place behind a (each missed the other's bid).
  AuctionEngine c("c", AuctionParams{});
  fleet::Task leader;
  leader.task_id = 2;
  leader.kind = fleet::TaskKind::kConvoy;
  leader.issuer = "a";
  leader.chain = {"a"};
  leader.target = "a";
  c.on_task(leader);
  c.on_bid(fleet::Bid{2, "c", 5.0, 0.0});
  c.tick(0.0, Pose{});
  const auto won = c.tick(2.1, Pose{});  // c heard only its own bid: it wins
  ASSERT_TRUE(won.won.has_value());
  EXPECT_EQ(c.chain(), (std::vector<std::string>{"a", "c"}));
  fleet::Task from_b = leader;  // b's "follow me" for the next place, same id as c's
  from_b.task_id = 3;
  from_b.issuer = "b";
  from_b.target = "b";
  from_b.chain = {"a", "b"};
  from_b.posted_s = 2.1;
  c.on_task(from_b);
  EXPECT_EQ(c.chain(), (std::vector<std::string>{"a", "b"}));
  EXPECT_FALSE(c.assigned());
  const auto after = c.tick(2.2, Pose{});
  EXPECT_TRUE(after.withdrawn);
  // c now bids for the place behind b and wins it.
  bool bid_for_b = false;
  for (const auto& m : after.to_send) {
    if (const auto* bid = std::get_if<fleet::Bid>(&m)) bid_for_b |= bid->task_id == 3;
  }
  EXPECT_TRUE(bid_for_b);
  const auto again = c.tick(4.2, Pose{});
  ASSERT_TRUE(again.won.has_value());
  EXPECT_EQ(again.won->target, "b");
  EXPECT_EQ(c.chain(), (std::vector<std::string>{"a", "b", "c"}));
  // c's own voided re-posts, and chains built on them, are ignored from now on.
  fleet::Task stale = from_b;
  stale.task_id = 9;
  stale.issuer = "x";
  stale.chain = {"a", "c", "x"};
  c.on_task(stale);
  EXPECT_EQ(c.chain(), (std::vector<std::string>{"a", "b", "c"}));
}

TEST(AuctionEngine, TheKeeperIgnoresTheVoidedClaim) {
  AuctionEngine b("b", AuctionParams{});
  fleet::Task mine;
  mine.task_id = 3;
  mine.kind = fleet::TaskKind::kConvoy;
  mine.issuer = "b";
  mine.chain = {"a", "b"};
  b.on_task(mine);
  fleet::Task from_c = mine;
  from_c.issuer = "c";
  from_c.chain = {"a", "c"};
  b.on_task(from_c);
  EXPECT_EQ(b.chain(), (std::vector<std::string>{"a", "b"}));
  EXPECT_FALSE(b.tick(0.1, Pose{}).withdrawn);
}

TEST(AuctionParams, BadValuesThrow) {
  AuctionParams p;
  p.bid_window_s = 0.0;
  EXPECT_THROW(p.validate(), std::invalid_argument);
  p = {};
  p.rebid_period_s = 5.0;  // longer than the window
  EXPECT_THROW(p.validate(), std::invalid_argument);
  p = {};
  p.turn_radius_m = -1.0;
  EXPECT_THROW(p.validate(), std::invalid_argument);
  p = {};
  p.reopen_period_s = 1.0;  // shorter than the bid window
  EXPECT_THROW(p.validate(), std::invalid_argument);
}

}  // namespace
}  // namespace convoy::auction
