// Recursive auctions over the in-memory bus: every vehicle computes the same order.
#include "convoy/auction/auction_engine.h"

#include <gtest/gtest.h>

#include <cstdint>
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

// The task a step posts, if any.
std::optional<fleet::Task> posted(const AuctionEngine::Step& step) {
  for (const auto& m : step.to_send) {
    if (const auto* t = std::get_if<fleet::Task>(&m)) return *t;
  }
  return std::nullopt;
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
  // b wins the place behind a and posts its task; c claims the same place.
  AuctionEngine b("b", AuctionParams{});
  fleet::Task leader;
  leader.task_id = 2;
  leader.kind = fleet::TaskKind::kConvoy;
  leader.issuer = "a";
  leader.chain = {"a"};
  leader.target = "a";
  b.on_task(leader);
  b.tick(0.0, Pose{});
  const auto won = b.tick(2.1, Pose{});
  ASSERT_TRUE(won.won.has_value());
  ASSERT_TRUE(posted(won).has_value());
  fleet::Task from_c = *posted(won);
  from_c.issuer = "c";
  from_c.target = "c";
  from_c.chain = {"a", "c"};
  b.on_task(from_c);
  EXPECT_EQ(b.chain(), (std::vector<std::string>{"a", "b"}));
  EXPECT_FALSE(b.tick(2.2, Pose{}).withdrawn);
}

// The "follow me" task `issuer` posts at the tail of `chain`.
fleet::Task follow_me(std::uint32_t id, const std::string& issuer, std::vector<std::string> chain,
                      double posted_s) {
  fleet::Task t;
  t.task_id = id;
  t.kind = fleet::TaskKind::kConvoy;
  t.issuer = issuer;
  t.target = issuer;
  t.chain = std::move(chain);
  t.posted_s = posted_s;
  return t;
}

// `name` wins a waypoint task alone and posts its "follow me" task (id 2); returns the time.
double lead_alone(AuctionEngine& e) {
  fleet::Task route;
  route.task_id = 1;
  route.issuer = "gs";
  route.points = {{0.0, 0.0}, {100.0, 0.0}};
  e.on_task(route);
  e.tick(0.0, Pose{});
  const auto won = e.tick(2.1, Pose{});
  EXPECT_TRUE(won.won.has_value() && won.won->leader);
  return 2.1;
}

TEST(AuctionEngine, AVehicleThatCouldJoinMakesTheTailReopenSoon) {
  AuctionParams p;  // reopen every 30 s, 3 s when a candidate was heard
  AuctionEngine t("t", p);
  const double won_s = lead_alone(t);
  t.tick(won_s + 2.1, Pose{});  // its task closes without bids
  EXPECT_FALSE(posted(t.tick(won_s + 6.0, Pose{})).has_value());
  t.note_candidate("late");  // e.g. a vehicle cut off and heard again, free
  const auto step = t.tick(won_s + 6.1, Pose{});
  ASSERT_TRUE(posted(step).has_value());
  EXPECT_EQ(posted(step)->chain, (std::vector<std::string>{"t"}));
  t.note_candidate("t");        // itself, or one in the chain, is no candidate
  t.tick(won_s + 8.2, Pose{});  // that task closes
  EXPECT_FALSE(posted(t.tick(won_s + 12.0, Pose{})).has_value());
}

// A vehicle whose process restarted hears the old tasks again (they are transient-local),
// some naming it in its old place. Free, it holds no place in any of them; winning the tail
// it follows the tail, with the rank of the place it won.
TEST(AuctionEngine, ARestartedVehicleIgnoresItsOldPlaceAndTakesTheOneItWins) {
  AuctionEngine c("c", AuctionParams{});
  const auto convoy_task = [](std::uint32_t id, std::vector<std::string> chain, double posted_s) {
    fleet::Task t;
    t.task_id = id;
    t.kind = fleet::TaskKind::kConvoy;
    t.issuer = chain.back();
    t.target = chain.back();
    t.posted_s = posted_s;
    t.chain = std::move(chain);
    return t;
  };
  c.on_task(convoy_task(2, {"a"}, 2.0));
  c.on_task(convoy_task(3, {"a", "c"}, 4.0));       // its old incarnation's place
  c.on_task(convoy_task(4, {"a", "c", "b"}, 6.0));  // b behind it then
  EXPECT_EQ(c.rank_of("c"), -1);
  EXPECT_EQ(c.chain(), (std::vector<std::string>{"a", "b"}));
  c.tick(100.0, Pose{});                         // all of those closed long ago
  c.on_task(convoy_task(9, {"a", "b"}, 100.0));  // b, the tail now, re-opens
  c.tick(100.1, Pose{});
  const auto step = c.tick(102.2, Pose{});
  ASSERT_TRUE(step.won.has_value());
  EXPECT_EQ(step.won->target, "b");
  EXPECT_EQ(step.won->rank, 2);
  EXPECT_EQ(c.chain(), (std::vector<std::string>{"a", "b", "c"}));
  EXPECT_EQ(c.rank_of("c"), 2);
  EXPECT_EQ(c.target_of("c"), "b");
}

TEST(AuctionEngine, AConvoyBehindAnotherJoinsItsTailAsABlock) {
  // x leads [x, y]; after a partition it finds the convoy [a, b] ahead of it.
  AuctionEngine x("x", AuctionParams{});
  const double won_s = lead_alone(x);
  const fleet::Task from_y = follow_me(3, "y", {"x", "y"}, won_s);
  x.on_bid(fleet::Bid{2, "y", 3.0, won_s});
  x.on_task(from_y);
  x.tick(won_s + 2.1, Pose{});  // y's task closes (nobody else to join)
  ASSERT_EQ(x.chain(), (std::vector<std::string>{"x", "y"}));
  // b re-opens [a, b]; its ids are counted apart from ours.
  x.on_task(follow_me(3, "b", {"a", "b"}, 40.0));
  // Not told it is behind, a leader never bids.
  for (const auto& m : x.tick(40.0, Pose{}).to_send)
    EXPECT_FALSE(std::holds_alternative<fleet::Bid>(m));
  x.merge_behind("a");
  bool bid = false;
  for (const auto& m : x.tick(40.6, Pose{}).to_send) bid |= std::holds_alternative<fleet::Bid>(m);
  EXPECT_TRUE(bid);
  const auto step = x.tick(42.1, Pose{});
  ASSERT_TRUE(step.won.has_value());
  EXPECT_FALSE(step.won->leader);
  EXPECT_EQ(step.won->target, "b");
  EXPECT_EQ(step.won->rank, 2);
  const std::vector<std::string> merged = {"a", "b", "x", "y"};
  EXPECT_EQ(x.chain(), merged);
  ASSERT_TRUE(posted(step).has_value());
  EXPECT_EQ(posted(step)->chain, merged);  // y learns its new place from it
  EXPECT_GT(posted(step)->task_id, 3u);
  AuctionEngine y("y", AuctionParams{});  // y won its place behind x
  y.on_task(follow_me(2, "x", {"x"}, 0.0));
  y.tick(0.0, Pose{});
  ASSERT_TRUE(y.tick(2.1, Pose{}).won.has_value());
  y.on_task(from_y);
  y.on_task(*posted(step));
  EXPECT_EQ(y.chain(), merged);
  EXPECT_EQ(y.target_of("y"), "x");
  EXPECT_EQ(y.rank_of("y"), 3);
}

TEST(AuctionEngine, AFollowerIsNoBlockToMerge) {
  // Only a leader bids for its convoy: y, told so, stays where it is.
  AuctionEngine y("y", AuctionParams{});
  y.on_task(follow_me(2, "x", {"x"}, 0.0));
  y.tick(0.0, Pose{});
  ASSERT_TRUE(y.tick(2.1, Pose{}).won.has_value());
  y.on_task(follow_me(7, "b", {"a", "b"}, 10.0));
  y.merge_behind("a");
  for (const auto& m : y.tick(10.0, Pose{}).to_send)
    EXPECT_FALSE(std::holds_alternative<fleet::Bid>(m));
  EXPECT_FALSE(y.tick(12.1, Pose{}).won.has_value());
}

TEST(AuctionEngine, TwoTasksUnderOneIdKeepTheFirstIssuerAndTheOtherPostsAgain) {
  // After a partition, the tails of two convoys post task 13 at once.
  AuctionEngine z("z", AuctionParams{});  // z's tail task loses the id to a's
  const double won_s = lead_alone(z);
  z.tick(won_s + 2.1, Pose{});
  z.note_candidate("a");
  const auto own = posted(z.tick(won_s + 5.2, Pose{}));
  ASSERT_TRUE(own.has_value());
  fleet::Task theirs = *own;
  theirs.issuer = "a";
  theirs.target = "a";
  theirs.chain = {"q", "a"};  // the tail of another convoy
  z.on_task(theirs);
  const auto again = posted(z.tick(won_s + 5.3, Pose{}));
  ASSERT_TRUE(again.has_value());
  EXPECT_EQ(again->issuer, "z");
  EXPECT_GT(again->task_id, own->task_id);
  // A third vehicle that heard z's first keeps a's under that id, and then z's new one.
  AuctionEngine m("m", AuctionParams{});
  m.on_task(*own);
  m.on_task(theirs);
  m.on_task(*own);  // z's late copy: a's stays
  m.on_task(*again);
  const Pose far{0.0, -50.0, 0.0};
  m.tick(won_s + 5.4, far);
  m.on_bid(fleet::Bid{own->task_id, "x", 1.0, won_s + 5.4});
  const auto step = m.tick(won_s + 5.4 + 2.1, far);
  // m bid on both, and x's lower bid took a's place; m wins z's.
  ASSERT_TRUE(step.won.has_value());
  EXPECT_EQ(step.won->target, "z");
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
