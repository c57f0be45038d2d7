// The agent behind its ports: ground commands, roles.
#include "convoy/agent/agent.h"

#include <gtest/gtest.h>

#include <map>
#include <memory>

#include <array>
#include <functional>

#include <cmath>
#include <limits>

#include "convoy/common/validation.h"
#include "convoy/fleet/memory_bus.h"

namespace convoy::agent {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

AgentParams params(const std::string& name) {
  AgentParams p;
  p.name = name;
  p.waypoint.points = {{0.0, 50.0}};
  return p;
}

// The ground station's two-waypoint route.
fleet::Task route_task() {
  fleet::Task task;
  task.task_id = 1;
  task.issuer = "gs";
  task.points = {{0.0, 50.0}, {50.0, 50.0}};
  return task;
}

TEST(Agent, MalformedSamplesNeverReachTheHelm) {
  fleet::MemoryBus bus(fleet::CommsParams{}, 1);
  fleet::FleetPort& port = bus.connect("abe");
  fleet::FleetPort& radio = bus.connect("intruder");
  Agent a(params("abe"), port);
  radio.publish(fleet::NodeReport{"ben", kNaN, 0.0, 0.0, 1.0, 0.0, Role::kIdle});
  radio.publish(fleet::NodeReport{"cal", 0.0, 0.0, 0.0, -1.0, 0.0, Role::kIdle});
  radio.publish(fleet::Bid{1, "", 1.0, 0.0});
  bus.advance_to(0.0);
  a.tick(0.0, NavInput{});
  EXPECT_EQ(a.rejected().total(), 3u);
  EXPECT_EQ(a.rejected().non_finite, 1u);
  EXPECT_EQ(a.rejected().out_of_range, 1u);
  EXPECT_EQ(a.rejected().bad_name, 1u);
}

TEST(Agent, WinsTheWaypointTaskAndLeadsThenHaltStopsIt) {
  fleet::MemoryBus bus(fleet::CommsParams{}, 1);
  fleet::FleetPort& port = bus.connect("abe");
  fleet::FleetPort& gs = bus.connect("gs");
  Agent a(params("abe"), port);
  gs.publish(route_task());
  NavInput nav;
  nav.heading_deg = 0.0;
  nav.speed_mps = 0.5;
  frontseat::ThrusterPair cmd;
  for (int i = 0; i <= 30; ++i) {  // 3 s: the 2 s bid window closes
    const double t = 0.1 * i;
    nav.stamp_s = t;
    bus.advance_to(t);
    cmd = a.tick(t, nav);
  }
  EXPECT_EQ(a.snapshot().role, Role::kLeader);
  EXPECT_GT(cmd.left_pct + cmd.right_pct, 0.0);  // driving to the first waypoint
  gs.publish(fleet::GroundCommand{
      .kind = fleet::GroundCommandKind::kHalt, .stamp_s = 3.0, .command_id = 1, .vehicle = {}});
  bus.advance_to(3.1);
  nav.stamp_s = 3.1;
  cmd = a.tick(3.1, nav);
  EXPECT_TRUE(a.snapshot().halted);
  EXPECT_EQ(cmd.left_pct, 0.0);
  EXPECT_EQ(cmd.right_pct, 0.0);
  gs.publish(fleet::GroundCommand{
      .kind = fleet::GroundCommandKind::kResume, .stamp_s = 3.2, .command_id = 2, .vehicle = {}});
  for (int i = 32; i <= 40; ++i) {  // the speed PID builds thrust up again from zero
    const double t = 0.1 * i;
    nav.stamp_s = t;
    bus.advance_to(t);
    cmd = a.tick(t, nav);
  }
  EXPECT_FALSE(a.snapshot().halted);
  EXPECT_GT(cmd.left_pct + cmd.right_pct, 0.0);  // driving again
  EXPECT_EQ(a.snapshot().last_command_id, 2u);
}

TEST(Agent, WithoutNavigationTheFrontseatZeroesTheThrustersOnceTheInputIsStale) {
  fleet::MemoryBus bus(fleet::CommsParams{}, 1);
  fleet::FleetPort& port = bus.connect("abe");
  fleet::FleetPort& gs = bus.connect("gs");
  AgentParams p = params("abe");
  Agent a(p, port);
  gs.publish(route_task());
  NavInput nav;
  nav.speed_mps = 0.5;
  frontseat::ThrusterPair cmd;
  for (int i = 0; i <= 30; ++i) {
    nav.stamp_s = 0.1 * i;
    bus.advance_to(nav.stamp_s);
    cmd = a.tick(nav.stamp_s, nav);
  }
  ASSERT_GT(cmd.left_pct + cmd.right_pct, 0.0);
  const std::uint64_t published = bus.counters().sent;
  // Navigation stops at t = 3.0 s: the last command holds until the input is stale.
  cmd = a.hold(3.0 + 0.5 * p.frontseat.stale_timeout_s);
  EXPECT_GT(cmd.left_pct + cmd.right_pct, 0.0);
  cmd = a.hold(3.0 + 1.5 * p.frontseat.stale_timeout_s);
  EXPECT_EQ(cmd.left_pct, 0.0);
  EXPECT_EQ(cmd.right_pct, 0.0);
  EXPECT_NE(a.snapshot().frontseat.status, frontseat::FrontseatStatus::kActive);
  EXPECT_EQ(a.snapshot().role, Role::kLeader);  // the autonomy is untouched
  EXPECT_EQ(bus.counters().sent, published);    // and says nothing while it holds
  nav.stamp_s = 6.5;                            // navigation is back: the loops drive again
  for (int i = 0; i < 10; ++i, nav.stamp_s += 0.1) {
    bus.advance_to(nav.stamp_s);
    cmd = a.tick(nav.stamp_s, nav);
  }
  EXPECT_GT(cmd.left_pct + cmd.right_pct, 0.0);
}

// A fleet port that also passes on "vehicle lost" signals, as the DDS port does from
// liveliness.
class SignallingPort : public fleet::FleetPort {
 public:
  explicit SignallingPort(fleet::FleetPort& inner) : inner_(inner) {}
  void publish(const fleet::FleetMessage& m) override {
    if (cut || (mute_reports && std::holds_alternative<fleet::NodeReport>(m))) return;
    inner_.publish(m);
  }
  std::vector<fleet::FleetMessage> take_inbox() override {
    std::vector<fleet::FleetMessage> in = inner_.take_inbox();
    if (cut) in.clear();
    return in;
  }
  std::vector<std::string> take_lost_peers() override {
    std::vector<std::string> out;
    out.swap(lost);
    return out;
  }
  std::vector<std::string> lost;
  bool cut = false;           ///< cut off the radio: hears nothing, is heard by nobody
  bool mute_reports = false;  ///< its node reports are lost, its other messages are not

 private:
  fleet::FleetPort& inner_;
};

struct Trio {
  fleet::MemoryBus bus{fleet::CommsParams{}, 1};
  std::vector<std::unique_ptr<SignallingPort>> ports;
  std::vector<std::unique_ptr<Agent>> agents;
  std::vector<NavInput> navs;
  double t = 0.0;
  /// `adjust` changes every agent's parameters before it starts.
  explicit Trio(const std::function<void(AgentParams&)>& adjust = {}) {
    // In a line south of the route's first point, facing it: the order is a > b > c.
    const char* names[] = {"a", "b", "c"};
    for (int i = 0; i < 3; ++i) {
      ports.push_back(std::make_unique<SignallingPort>(bus.connect(names[i])));
      AgentParams p = params(names[i]);
      if (adjust) adjust(p);
      agents.push_back(std::make_unique<Agent>(p, *ports.back()));
      NavInput n;
      n.y_m = 40.0 - 10.0 * i;
      navs.push_back(n);
    }
    fleet::FleetPort& gs = bus.connect("gs");
    fleet::Task task;
    task.task_id = 1;
    task.issuer = "gs";
    task.points = {{0.0, 50.0}, {50.0, 50.0}};
    gs.publish(task);
    run(12.0, {true, true, true});
  }
  void run(double seconds, std::array<bool, 3> alive) {
    for (const double end = t + seconds; t < end; t += 0.1) {
      bus.advance_to(t);
      for (int i = 0; i < 3; ++i) {
        if (!alive[static_cast<std::size_t>(i)]) continue;
        navs[static_cast<std::size_t>(i)].stamp_s = t;
        thrust[static_cast<std::size_t>(i)] =
            agents[static_cast<std::size_t>(i)]->tick(t, navs[static_cast<std::size_t>(i)]);
      }
    }
  }
  std::array<frontseat::ThrusterPair, 3> thrust{};  ///< each agent's last output
};

TEST(Agent, ASilentTargetIsLostAndItsFollowerFollowsTheOneAhead) {
  Trio trio;
  Agent& c = *trio.agents[2];
  ASSERT_EQ(c.auction().chain(), (std::vector<std::string>{"a", "b", "c"}));
  ASSERT_EQ(c.snapshot().target, "b");
  // b falls silent while c still hears a: not yet lost after 2 s, lost after
  // target_lost_timeout_s (3 s).
  trio.run(2.0, {true, false, true});
  EXPECT_EQ(c.snapshot().target, "b");
  EXPECT_TRUE(c.lost_peers().empty());
  trio.run(2.0, {true, false, true});
  EXPECT_EQ(c.snapshot().target, "a");
  EXPECT_EQ(c.snapshot().rank, 1);
  EXPECT_EQ(c.lost_peers(), (std::vector<std::string>{"b"}));
  EXPECT_EQ(trio.agents[0]->snapshot().follower, "c");  // a hands its points on to c now
}

// Hearing nobody at all (most likely this vehicle is the one cut off), a follower keeps its
// target the whole peer_lost_timeout_s: giving it up sooner would make it take the lead of a
// convoy of one for every short dropout of its own radio.
TEST(Agent, AFollowerThatHearsNobodyWaitsTheFullTimeoutForItsTarget) {
  Trio trio;
  Agent& c = *trio.agents[2];
  trio.ports[2]->cut = true;
  trio.run(6.0, {true, true, true});
  EXPECT_EQ(c.snapshot().target, "b");
  EXPECT_EQ(c.snapshot().role, Role::kFollower);
  EXPECT_TRUE(c.lost_peers().empty());
  trio.run(3.0, {true, true, true});  // past the 8 s: everyone lost, c stops, free
  EXPECT_EQ(c.snapshot().role, Role::kIdle);
}

// A lossy radio can drop a vehicle's node reports for seconds while its other messages (trail
// points, errors, statuses) get through: it is alive, and not declared lost.
TEST(Agent, AnyMessageFromATargetShowsItIsAlive) {
  Trio trio;
  Agent& c = *trio.agents[2];
  trio.ports[1]->mute_reports = true;
  trio.run(12.0, {true, true, true});
  EXPECT_EQ(c.snapshot().target, "b");
  EXPECT_TRUE(c.lost_peers().empty());
}

// After an outage of every link, the short timeout starts when others are heard again: the
// target that is heard a moment later than the rest is not given up for the outage.
TEST(Agent, AfterAnOutageEveryoneHasTheShortTimeoutToBeHeardAgain) {
  Trio trio;
  Agent& c = *trio.agents[2];
  trio.ports[1]->cut = true;
  trio.ports[2]->cut = true;  // c hears nobody for 5 s
  trio.run(5.0, {true, true, true});
  trio.ports[2]->cut = false;  // c hears a again; b stays silent
  trio.run(1.5, {true, true, true});
  EXPECT_EQ(c.snapshot().target, "b");
  EXPECT_TRUE(c.lost_peers().empty());
  trio.run(2.5, {true, true, true});  // 3 s and more since a was heard again: b is given up
  EXPECT_EQ(c.snapshot().target, "a");
}

TEST(Agent, ALostSignalFromTheNetworkActsAtOnce) {
  Trio trio;
  trio.ports[2]->lost.push_back("b");
  trio.run(0.2, {true, true, true});
  EXPECT_EQ(trio.agents[2]->snapshot().target, "a");
  // b's reports no longer count: it stays out of the chain.
  trio.run(2.0, {true, true, true});
  EXPECT_EQ(trio.agents[2]->auction().chain(), (std::vector<std::string>{"a", "c"}));
}

TEST(Agent, AVehicleCutOffAndHeardAgainIsNoLongerLost) {
  Trio trio;
  Agent& a = *trio.agents[0];
  Agent& c = *trio.agents[2];
  trio.run(10.0, {true, false, true});  // b cut off for longer than the 8 s timeout
  ASSERT_EQ(c.lost_peers(), (std::vector<std::string>{"b"}));
  ASSERT_EQ(c.snapshot().target, "a");
  trio.run(1.0, {true, true, true});  // b is heard again: a contact, no longer lost
  EXPECT_TRUE(c.lost_peers().empty());
  EXPECT_TRUE(a.lost_peers().empty());
  // Its reports count again: a newer auction may place it (AuctionEngine restore_vehicle).
  EXPECT_EQ(c.auction().rank_of("b"), -1);  // not in its old place
}

TEST(Agent, WhenTheLeaderIsLostTheNextVehicleLeadsTheRoute) {
  Trio trio;
  Agent& b = *trio.agents[1];
  Agent& c = *trio.agents[2];
  ASSERT_EQ(b.snapshot().role, Role::kFollower);
  ASSERT_EQ(b.snapshot().target, "a");
  trio.run(10.0, {false, true, true});  // a falls silent for longer than the 8 s timeout
  EXPECT_EQ(b.snapshot().role, Role::kLeader);
  EXPECT_EQ(b.lost_peers(), (std::vector<std::string>{"a"}));
  EXPECT_EQ(c.snapshot().role, Role::kFollower);
  EXPECT_EQ(c.snapshot().target, "b");
  EXPECT_EQ(c.snapshot().rank, 1);
  // b drives the route (from the leg it is on): its helm decides on a course, and it seeds
  // trail points for c.
  trio.run(3.0, {false, true, true});
  EXPECT_GT(b.snapshot().decision.speed_mps, 0.0);
  EXPECT_GT(c.snapshot().follow.queue_length, 0u);
}

TEST(Agent, ANewLeaderDrivesOnFromTheLegItIsOnNotBackToTheFirstPoint) {
  Trio trio;
  Agent& b = *trio.agents[1];
  // The convoy is on the route's second leg, (0, 50) -> (50, 50), heading east, when its
  // leader falls silent: b takes the lead there and heads on east.
  for (int i = 0; i < 3; ++i) {
    trio.navs[static_cast<std::size_t>(i)].x_m = 40.0 - 10.0 * i;
    trio.navs[static_cast<std::size_t>(i)].y_m = 50.0;
    trio.navs[static_cast<std::size_t>(i)].heading_deg = 90.0;
  }
  trio.run(10.0, {false, true, true});
  ASSERT_EQ(b.snapshot().role, Role::kLeader);
  EXPECT_NEAR(b.snapshot().decision.course_deg, 90.0, 15.0);
}

TEST(Agent, AfterALeaderIsCutOffTheTwoConvoysMergeBehindIt) {
  Trio trio;
  Agent& a = *trio.agents[0];
  Agent& b = *trio.agents[1];
  Agent& c = *trio.agents[2];
  trio.ports[0]->cut = true;  // a hears nobody and nobody hears it, for 12 s
  trio.run(12.0, {true, true, true});
  ASSERT_EQ(b.snapshot().role, Role::kLeader);  // b leads [b, c], a leads [a]
  ASSERT_EQ(a.snapshot().role, Role::kLeader);
  trio.ports[0]->cut = false;
  trio.run(10.0, {true, true, true});
  // b's convoy is behind a (all face north, a ahead): it joins a's tail as a block.
  const std::vector<std::string> chain = {"a", "b", "c"};
  for (const auto& agent : trio.agents) EXPECT_EQ(agent->auction().chain(), chain) << agent->name();
  EXPECT_EQ(a.snapshot().role, Role::kLeader);
  EXPECT_EQ(b.snapshot().role, Role::kFollower);
  EXPECT_EQ(b.snapshot().target, "a");
  EXPECT_EQ(c.snapshot().target, "b");
  EXPECT_EQ(c.snapshot().rank, 2);
  EXPECT_EQ(a.snapshot().follower, "b");
}

TEST(Agent, AMiddleVehicleCutOffRejoinsAtTheTailWithinSecondsOfTheHeal) {
  Trio trio;
  Agent& b = *trio.agents[1];
  Agent& c = *trio.agents[2];
  trio.ports[1]->cut = true;
  trio.run(12.0, {true, true, true});
  ASSERT_EQ(c.snapshot().target, "a");
  // b, hearing nobody, does not lead a convoy of its own: it stops, free, where the others
  // expect a lost vehicle.
  EXPECT_EQ(b.snapshot().role, Role::kIdle);
  EXPECT_EQ(b.snapshot().frontseat.thrusters.left_pct, 0.0);
  trio.ports[1]->cut = false;
  // The tail, c, hears b free and re-opens the convoy 3 s after its last task (not 30 s).
  trio.run(8.0, {true, true, true});
  EXPECT_EQ(b.snapshot().role, Role::kFollower);
  EXPECT_EQ(b.snapshot().target, "c");
  for (const auto& agent : trio.agents) {
    EXPECT_EQ(agent->auction().chain(), (std::vector<std::string>{"a", "c", "b"})) << agent->name();
  }
}

// One vehicle lost alone while the rest are heard may only be cut off (it stops where it is):
// the leader drives slower, so that the convoy is not far off when it comes back, for
// wait_lost_s at most.
TEST(Agent, TheLeaderDrivesSlowerWhileAVehicleLostAloneMayComeBack) {
  Trio trio;
  Agent& a = *trio.agents[0];
  const behaviours::ConvoyPdParams& p = AgentParams{}.convoy_pd;
  const double route_mps = a.snapshot().decision.speed_mps;
  ASSERT_GT(route_mps - p.wait_lost_slowdown_mps, 0.0);
  trio.ports[1]->cut = true;
  trio.run(5.0, {true, true, true});  // a's follower b lost after 3 s
  ASSERT_EQ(a.lost_peers(), (std::vector<std::string>{"b"}));
  const double slow_mps = std::max(p.wait_min_speed_mps, route_mps - p.wait_lost_slowdown_mps);
  EXPECT_NEAR(a.snapshot().decision.speed_mps, slow_mps, 0.051);
  trio.run(p.wait_lost_s, {true, true, true});  // waited long enough: b is not coming back
  EXPECT_NEAR(a.snapshot().decision.speed_mps, route_mps, 0.051);
}

// Two lost at once may be a convoy of their own driving on behind, which cannot see ours; a
// leader that hears nobody is the one cut off, with its convoy driving on behind it. Slowing
// down would only bring them onto it blind.
// While its convoy first forms, the leader waits for the follower lagging most, until every
// follower is close at once; then it drives the route's speed, whoever lags later.
TEST(Agent, TheLeaderWaitsForItsConvoyToFormOnce) {
  Trio trio([](AgentParams& p) { p.convoy_pd.wait_formation_s = 100.0; });
  Agent& a = *trio.agents[0];
  const double route_mps = AgentParams{}.waypoint.speed_mps;
  // b and c 10 m behind their targets: 3 m from r_d, 1 m more than the 2 m allowed.
  trio.run(2.0, {true, true, true});
  EXPECT_NEAR(a.snapshot().decision.speed_mps, route_mps - 0.1, 0.051);
  trio.navs[1].y_m = 33.5;  // both within 2 m of r_d
  trio.navs[2].y_m = 27.0;
  trio.run(2.0, {true, true, true});
  EXPECT_NEAR(a.snapshot().decision.speed_mps, route_mps, 0.051);
  trio.navs[2].y_m = 10.0;  // c drops back 16 m: formed once, no more waiting
  trio.run(2.0, {true, true, true});
  EXPECT_NEAR(a.snapshot().decision.speed_mps, route_mps, 0.051);

  // Never slower than wait_formation_max_slowdown_mps under the route's speed.
  Trio capped([](AgentParams& p) {
    p.convoy_pd.wait_formation_s = 100.0;
    p.convoy_pd.wait_formation_max_slowdown_mps = 0.2;
  });
  capped.navs[2].y_m = 15.0;  // c 15 m behind b: 0.1 x (8 - 2) = 0.6 m/s, capped at 0.2
  capped.run(2.0, {true, true, true});
  EXPECT_NEAR(capped.agents[0]->snapshot().decision.speed_mps, route_mps - 0.2, 0.051);
}

TEST(Agent, TheLeaderDoesNotSlowForAGroupLostOrWhenItIsTheOneCutOff) {
  for (const bool leader_cut : {false, true}) {
    SCOPED_TRACE(leader_cut ? "a cut off" : "b and c cut off");
    Trio trio;
    Agent& a = *trio.agents[0];
    const double route_mps = a.snapshot().decision.speed_mps;
    if (leader_cut) {
      trio.ports[0]->cut = true;
    } else {
      trio.ports[1]->cut = true;
      trio.ports[2]->cut = true;
    }
    trio.run(10.0, {true, true, true});
    ASSERT_EQ(a.lost_peers(), (std::vector<std::string>{"b", "c"}));
    EXPECT_NEAR(a.snapshot().decision.speed_mps, route_mps, 0.051);
  }
}

TEST(Agent, StatusCountsThePeersItHears) {
  Trio trio;
  fleet::FleetPort& gs = trio.bus.connect("watcher");
  trio.run(2.0, {true, true, true});
  std::map<std::string, int> heard;
  for (const auto& m : gs.take_inbox()) {
    if (const auto* st = std::get_if<fleet::ConvoyStatus>(&m)) heard[st->vehicle] = st->peers_heard;
  }
  EXPECT_EQ(heard, (std::map<std::string, int>{{"a", 2}, {"b", 2}, {"c", 2}}));
  // c falls silent: after the contact timeout the others hear one peer each.
  trio.run(20.0, {true, true, false});
  heard.clear();
  for (const auto& m : gs.take_inbox()) {
    if (const auto* st = std::get_if<fleet::ConvoyStatus>(&m)) heard[st->vehicle] = st->peers_heard;
  }
  EXPECT_EQ(heard["a"], 1);
  EXPECT_EQ(heard["b"], 1);
}

fleet::GroundCommand command(fleet::GroundCommandKind kind, std::uint32_t id,
                             std::string vehicle = {}) {
  fleet::GroundCommand c;
  c.kind = kind;
  c.command_id = id;
  c.vehicle = std::move(vehicle);
  return c;
}

std::map<std::string, fleet::ConvoyStatus> latest_statuses(fleet::FleetPort& port) {
  std::map<std::string, fleet::ConvoyStatus> out;
  for (const auto& m : port.take_inbox()) {
    if (const auto* st = std::get_if<fleet::ConvoyStatus>(&m)) out[st->vehicle] = *st;
  }
  return out;
}

TEST(Agent, EachCommandIdIsAppliedOnceSoALateCopyOfAHaltCannotUndoAResume) {
  Trio trio;
  fleet::FleetPort& op = trio.bus.connect("op");
  op.publish(command(fleet::GroundCommandKind::kHalt, 7));
  trio.run(0.3, {true, true, true});
  for (const auto& a : trio.agents) EXPECT_TRUE(a->snapshot().halted) << a->name();
  op.publish(command(fleet::GroundCommandKind::kResume, 8));
  trio.run(0.3, {true, true, true});
  op.publish(command(fleet::GroundCommandKind::kHalt, 7));  // re-sent copy, arriving late
  trio.run(0.3, {true, true, true});
  for (const auto& a : trio.agents) {
    EXPECT_FALSE(a->snapshot().halted) << a->name();
    EXPECT_EQ(a->snapshot().last_command_id, 8u) << a->name();
  }
}

TEST(Agent, ACommandForOneVehicleLeavesTheOthersAlone) {
  Trio trio;
  fleet::FleetPort& op = trio.bus.connect("op");
  op.publish(command(fleet::GroundCommandKind::kHalt, 9, "b"));
  trio.run(0.3, {true, true, true});
  EXPECT_FALSE(trio.agents[0]->snapshot().halted);
  EXPECT_TRUE(trio.agents[1]->snapshot().halted);
  EXPECT_FALSE(trio.agents[2]->snapshot().halted);
  EXPECT_EQ(trio.agents[0]->snapshot().last_command_id, 0u);  // not applied: not acknowledged
  EXPECT_EQ(trio.agents[1]->snapshot().last_command_id, 9u);
}

TEST(Agent, TheStatusRightAfterACommandAcknowledgesIt) {
  Trio trio;
  fleet::FleetPort& op = trio.bus.connect("op");
  trio.run(1.05, {true, true, true});
  op.take_inbox();
  op.publish(command(fleet::GroundCommandKind::kHalt, 11));
  trio.run(0.25, {true, true, true});  // well inside the 1 s status period
  const auto st = latest_statuses(op);
  ASSERT_EQ(st.size(), 3u);
  for (const auto& [name, s] : st) {
    EXPECT_EQ(s.last_command_id, 11u) << name;
    EXPECT_TRUE(s.halted) << name;
  }
}

TEST(Agent, AReturnedVehicleLeavesTheChainAndTheOneBehindFollowsTheOneAhead) {
  Trio trio;
  fleet::FleetPort& op = trio.bus.connect("op");
  op.publish(command(fleet::GroundCommandKind::kReturn, 12, "b"));
  trio.run(0.3, {true, true, true});
  const Agent& b = *trio.agents[1];
  EXPECT_EQ(b.snapshot().role, Role::kReturning);
  EXPECT_EQ(trio.agents[2]->snapshot().target, "a");
  EXPECT_EQ(trio.agents[2]->snapshot().rank, 1);
  EXPECT_EQ(trio.agents[0]->snapshot().follower, "c");
  EXPECT_TRUE(b.lost_peers().empty());
  EXPECT_TRUE(trio.agents[2]->lost_peers().empty());  // still there, still avoided
  // b drives home (where it first had navigation: where it is now), so it is home at once,
  // holding with zero thrust; it bids on nothing.
  trio.run(1.0, {true, true, true});
  EXPECT_EQ(b.snapshot().activity, fleet::Activity::kHome);
  EXPECT_EQ(b.snapshot().frontseat.thrusters.left_pct, 0.0);
  EXPECT_EQ(trio.agents[0]->auction().chain(), (std::vector<std::string>{"a", "c"}));
}

TEST(Agent, AVehicleSeenReturningLeavesTheChainEvenIfTheCommandWasMissed) {
  Trio trio;
  fleet::FleetPort& radio = trio.bus.connect("radio");
  // b's node report says it is returning (the command to b was lost on the way to c).
  radio.publish(fleet::NodeReport{"b", 0.0, 30.0, 0.0, 0.0, 100.0, Role::kReturning});
  trio.run(0.3, {true, false, true});
  EXPECT_EQ(trio.agents[2]->snapshot().target, "a");
  EXPECT_EQ(trio.agents[0]->snapshot().follower, "c");
}

TEST(Agent, AReturningVehicleDrivesHomeAndDrivesBackWhenItDrifts) {
  Trio trio;
  AgentParams p = params("d");
  p.return_home.home = Point2{0.0, 0.0};
  fleet::FleetPort& port = trio.bus.connect("d");
  Agent d(p, port);
  NavInput nav;
  nav.x_m = 30.0;
  nav.y_m = 0.0;
  nav.heading_deg = 270.0;
  fleet::FleetPort& op = trio.bus.connect("op");
  op.publish(command(fleet::GroundCommandKind::kReturn, 13, "d"));
  trio.bus.advance_to(trio.t);
  nav.stamp_s = trio.t;
  d.tick(trio.t, nav);
  EXPECT_EQ(d.snapshot().activity, fleet::Activity::kReturning);
  for (double t = trio.t + 0.1; t < trio.t + 3.0; t += 0.1) {
    nav.stamp_s = t;
    d.tick(t, nav);
  }
  EXPECT_NEAR(d.snapshot().decision.course_deg, 270.0, 5.0);  // heading home, to the west
  EXPECT_GT(d.snapshot().frontseat.thrusters.left_pct, 0.0);
  nav.x_m = 1.0;  // arrived
  for (double t = trio.t + 3.0; t < trio.t + 4.0; t += 0.1) {
    nav.stamp_s = t;
    d.tick(t, nav);
  }
  EXPECT_EQ(d.snapshot().activity, fleet::Activity::kHome);
  EXPECT_EQ(d.snapshot().frontseat.thrusters.right_pct, 0.0);
  nav.x_m = 8.0;  // drifted beyond the 5 m hold radius
  for (double t = trio.t + 4.0; t < trio.t + 5.0; t += 0.1) {
    nav.stamp_s = t;
    d.tick(t, nav);
  }
  EXPECT_EQ(d.snapshot().activity, fleet::Activity::kReturning);
}

TEST(Agent, AFollowerIsJoiningAndNotInRangeUntilItReachesItsTargetsTrail) {
  Trio trio;
  fleet::FleetPort& op = trio.bus.connect("op");
  trio.run(1.5, {true, true, true});
  // b sits 10 m behind a, 3 m off r_d, and has not yet reached a's trail (a's first point).
  fleet::ConvoyStatus b = latest_statuses(op).at("b");
  EXPECT_EQ(b.activity, fleet::Activity::kJoining);
  EXPECT_LE(std::abs(b.range_error_m), 4.0);
  EXPECT_FALSE(b.in_range);
  trio.navs[1].y_m = 39.0;  // at a's first point: captured, on the trail
  trio.run(1.5, {true, true, true});
  b = latest_statuses(op).at("b");
  EXPECT_EQ(b.activity, fleet::Activity::kConvoying);
}

// Under the baseline the leader hands on no trail (its first follower drops its own markers),
// and a follower hands each marker it removes to the one behind it.
TEST(Agent, UnderTheBaselineMarkersGoDownTheChainFromTheFirstFollowerOnly) {
  Trio trio([](AgentParams& p) { p.policy = behaviours::Policy::kBaseline; });
  fleet::FleetPort& op = trio.bus.connect("op");
  ASSERT_EQ(trio.agents[2]->auction().chain(), (std::vector<std::string>{"a", "b", "c"}));
  // a drives north at 1 m/s; b 8 m behind it on its track; c waits.
  std::map<std::string, int> points_from;
  for (int i = 0; i < 300; ++i) {
    trio.navs[0].y_m = 40.0 + 0.1 * i;
    trio.navs[0].speed_mps = 1.0;
    trio.navs[1].y_m = trio.navs[0].y_m - 8.0;
    trio.navs[1].speed_mps = 1.0;
    trio.run(0.1, {true, true, true});
    for (const fleet::FleetMessage& m : op.take_inbox()) {
      if (const auto* p = std::get_if<fleet::TrajectoryPoint>(&m)) {
        ++points_from[p->sender];
        EXPECT_EQ(p->recipient, "c");
        EXPECT_EQ(p->speed_mps, 0.0);
      }
    }
  }
  EXPECT_EQ(points_from.count("a"), 0u);
  EXPECT_GE(points_from["b"], 8);  // 30 m driven, a marker every 2-3 m
  EXPECT_EQ(points_from.count("c"), 0u);
}

// A follower holding station for want of a trail (c: b has not reached a's yet) turns on the
// spot to face its target when told to, and otherwise keeps its heading.
TEST(Agent, AFollowerHoldingForATrailPivotsToFaceItsTarget) {
  for (const bool pivot : {false, true}) {
    Trio trio([pivot](AgentParams& p) { p.convoy_pd.empty_queue_hold_pivot = pivot; });
    trio.navs[2].heading_deg = 180.0;  // c faces away from b, 10 m north of it
    trio.run(1.0, {true, true, true});
    ASSERT_TRUE(trio.agents[2]->snapshot().follow.holding);
    const frontseat::ThrusterPair c = trio.thrust[2];
    if (pivot) {
      EXPECT_LT(c.left_pct * c.right_pct, 0.0) << c.left_pct << " " << c.right_pct;
    } else {
      EXPECT_EQ(c.left_pct, 0.0);
      EXPECT_EQ(c.right_pct, 0.0);
    }
    trio.navs[2].heading_deg = 5.0;  // facing b: nothing more to turn
    trio.run(1.0, {true, true, true});
    EXPECT_EQ(trio.thrust[2].left_pct, 0.0);
    EXPECT_EQ(trio.thrust[2].right_pct, 0.0);
  }
}

TEST(AgentParams, ReturnRadiiMustNest) {
  AgentParams p = params("abe");
  p.return_home.hold_radius_m = 1.0;
  try {
    p.validate();
    ADD_FAILURE() << "no throw";
  } catch (const ConfigError& e) {
    EXPECT_EQ(std::string(e.what()),
              "agent.return.hold_radius_m = 1: must be larger than agent.return.slip_radius_m");
  }
}

TEST(AgentParams, TargetLostTimeoutLiesBetweenSilentAndLost) {
  for (const double bad : {0.5, 1.0, 9.0}) {
    AgentParams p = params("abe");
    p.target_lost_timeout_s = bad;
    try {
      p.validate();
      ADD_FAILURE() << "no throw for " << bad;
    } catch (const ConfigError& e) {
      EXPECT_NE(std::string(e.what()).find("agent.target_lost_timeout_s = "), std::string::npos);
      EXPECT_NE(std::string(e.what()).find("must be > agent.contact_silent_s"), std::string::npos);
    }
  }
}

TEST(AgentParams, BadNameThrowsWithTheQuotedValue) {
  AgentParams p = params("a b");
  try {
    p.validate();
    ADD_FAILURE() << "no throw";
  } catch (const ConfigError& e) {
    EXPECT_EQ(std::string(e.what()), "agent.name = \"a b\": must be 1-64 of [A-Za-z0-9_-]");
  }
}

}  // namespace
}  // namespace convoy::agent
