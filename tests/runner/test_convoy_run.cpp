// End-to-end: whole missions through the deterministic runner (agents, hulls, in-memory bus).
#include "convoy/runner/convoy_run.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <optional>

#include "convoy/common/data_files.h"
#include "convoy/common/validation.h"
#include "convoy/mission/mission_loader.h"
#include "convoy/network/scenario_loader.h"

namespace convoy::runner {
namespace {

// Three vehicles spread out west of a long rectangle, one lap: short enough for a unit test.
// (The paper's tight start cluster still gives one close pass while the convoy sorts itself
// out: open work, measured by convoy_bench on the stress circuit.)
mission::MissionConfig small_mission() {
  mission::MissionConfig m;
  m.name = "small";
  m.vehicles = {{"abe", -30.0, -20.0, 80.0, 0.0, {}},
                {"ben", -45.0, 5.0, 120.0, 0.0, {}},
                {"cal", -60.0, -35.0, 60.0, 0.0, {}}};
  m.waypoint.points = {{0.0, 0.0}, {120.0, 0.0}, {120.0, -60.0}, {0.0, -60.0}};
  m.waypoint.laps = 1;
  m.duration_s = 600.0;
  m.seed = 3;
  // The shipped missions' tuning for this hull (see missions/stress_circuit.pbtxt).
  m.frontseat.heading_pid.kp = 2.0;
  m.frontseat.heading_pid.kd = 1.5;
  m.convoy_pd.course_lookahead_m = 8.0;
  m.convoy_pd.max_speed_mps = 1.7;
  m.collision_avoidance.outer_range_m = 15.0;
  m.collision_avoidance.inner_range_m = 8.0;
  m.collision_avoidance.completed_range_m = 18.0;
  m.collision_avoidance.min_util_cpa_m = 3.0;
  m.collision_avoidance.max_util_cpa_m = 6.0;
  m.collision_avoidance.committed_time_s = 3.0;
  return m;
}

TEST(ConvoyRun, SmallMissionFormsByAuctionAndConvoys) {
  RunOptions o;
  o.policy = behaviours::Policy::kPd;
  const RunResult r = run_convoy(small_mission(), o);
  EXPECT_TRUE(r.convoy_formed);
  ASSERT_EQ(r.chain.size(), 3u);
  EXPECT_EQ(r.metrics.collisions, 0);
  EXPECT_GT(r.metrics.min_separation_m, 2.0);
  ASSERT_EQ(r.metrics.followers.size(), 2u);
  // Floors under what the run gives (PTIC 0.78 and 0.91, I_s 0.92), so that the test checks
  // that the convoy works, not the last digit of the tuning.
  EXPECT_GT(r.metrics.followers[0].ptic, 0.6);
  EXPECT_GT(r.metrics.followers[1].ptic, 0.6);
  EXPECT_GT(r.metrics.followers[0].I_s, 0.85);
  EXPECT_GT(r.sim_seconds, 100.0);
  EXPECT_LT(r.sim_seconds, 600.0);  // ended when the leader finished, not at the hard stop
}

TEST(ConvoyRun, RecordsEveryVehiclesDecisionsAtEachSampleWhenAsked) {
  RunOptions o;
  o.policy = behaviours::Policy::kPd;
  EXPECT_TRUE(run_convoy(small_mission(), o).decisions.empty());  // off by default
  o.record_decisions = true;
  const RunResult r = run_convoy(small_mission(), o);
  ASSERT_EQ(r.tracks.size(), 3u);
  const std::size_t samples = r.tracks.front().samples.size();
  ASSERT_EQ(r.decisions.size(), 3 * samples);
  const std::string& leader = r.chain.front();
  for (std::size_t i = 0; i < r.decisions.size(); ++i) {
    const DecisionSample& d = r.decisions[i];
    EXPECT_DOUBLE_EQ(d.t_s, r.tracks.front().samples[i / 3].t_s);
    if (d.role == agent::Role::kIdle) {
      EXPECT_FALSE(d.all_stop_reason.empty()) << d.t_s;
    }
  }
  // By the end the leader leads and each follower follows the vehicle ahead of it in the chain,
  // with the convoy behaviour's view and the helm's choice both recorded.
  for (std::size_t k = 0; k < 3; ++k) {
    const DecisionSample& d = r.decisions[r.decisions.size() - 3 + k];
    if (d.vehicle == leader) {
      EXPECT_EQ(d.role, agent::Role::kLeader);
      EXPECT_FALSE(d.follow_valid);
      continue;
    }
    EXPECT_EQ(d.role, agent::Role::kFollower);
    const auto at = std::find(r.chain.begin(), r.chain.end(), d.vehicle);
    ASSERT_NE(at, r.chain.end());
    ASSERT_NE(at, r.chain.begin());
    EXPECT_EQ(d.target, *(at - 1));
    EXPECT_EQ(d.rank, at - r.chain.begin());
    EXPECT_TRUE(d.follow_valid);
    EXPECT_NEAR(d.range_error_m, d.range_along_m - 7.0, 1e-9);
    EXPECT_GE(d.objectives, 1);
  }
}

TEST(ConvoyRun, AVehicleComingOnlineLateJoinsAtTheTail) {
  mission::MissionConfig m = small_mission();
  m.vehicles[0].start_s = 40.0;  // abe would lead from the start; offline, it misses every auction
  RunOptions o;
  o.policy = behaviours::Policy::kPd;
  const RunResult r = run_convoy(m, o);
  EXPECT_TRUE(r.convoy_formed);
  ASSERT_EQ(r.chain.size(), 3u);
  EXPECT_EQ(r.chain.back(), "abe");
  EXPECT_EQ(r.metrics.collisions, 0);
}

TEST(ConvoyRun, SameSeedGivesIdenticalResults) {
  RunOptions o;
  o.policy = behaviours::Policy::kPdPsc;
  o.loss = 0.1;
  const RunResult a = run_convoy(small_mission(), o);
  const RunResult b = run_convoy(small_mission(), o);
  EXPECT_EQ(a.chain, b.chain);
  EXPECT_EQ(a.sim_seconds, b.sim_seconds);
  ASSERT_EQ(a.metrics.followers.size(), b.metrics.followers.size());
  for (std::size_t k = 0; k < a.metrics.followers.size(); ++k) {
    EXPECT_EQ(a.metrics.followers[k].ptic, b.metrics.followers[k].ptic);
    EXPECT_EQ(a.metrics.followers[k].I_s, b.metrics.followers[k].I_s);
    EXPECT_EQ(a.metrics.followers[k].mean_abs_range_error_m,
              b.metrics.followers[k].mean_abs_range_error_m);
  }
  EXPECT_EQ(a.bus.delivered, b.bus.delivered);
  EXPECT_EQ(a.bus.dropped, b.bus.dropped);
  EXPECT_GT(a.bus.dropped, 0u);
}

TEST(ConvoyRun, ExtraAgentsArePlacedAndJoin) {
  RunOptions o;
  o.policy = behaviours::Policy::kPd;
  o.agents = 5;
  const RunResult r = run_convoy(small_mission(), o);
  EXPECT_EQ(r.agents, 5);
  EXPECT_TRUE(r.convoy_formed);
  EXPECT_EQ(r.chain.size(), 5u);
  EXPECT_EQ(r.metrics.collisions, 0);
  EXPECT_GT(r.metrics.all_ptic, 0.4);  // 0.61 measured
}

TEST(ConvoyRun, BadOptionsThrowNamingTheKey) {
  RunOptions o;
  o.agents = 1;
  EXPECT_THROW(run_convoy(small_mission(), o), ConfigError);
  RunOptions loss;
  loss.loss = 1.5;
  try {
    run_convoy(small_mission(), loss);
    ADD_FAILURE() << "no throw";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("comms.drop_fraction = 1.5"), std::string::npos);
  }
}

// The shipped stress circuit, one lap, run for duration_s whatever the leader does.
mission::MissionConfig stress_circuit(double duration_s) {
  mission::MissionConfig m = mission::load_mission(find_data_file("missions/stress_circuit.pbtxt"));
  m.waypoint.laps = 1;
  m.duration_s = duration_s;
  return m;
}

ScheduledCommand at(double t_s, fleet::GroundCommandKind kind, const std::string& vehicle = {}) {
  ScheduledCommand c;
  c.at_s = t_s;
  c.command.kind = kind;
  c.command.vehicle = vehicle;
  return c;
}

// Decisions by sample time.
std::map<double, std::vector<DecisionSample>> by_time(const RunResult& r) {
  std::map<double, std::vector<DecisionSample>> out;
  for (const DecisionSample& d : r.decisions) out[d.t_s].push_back(d);
  return out;
}

// The first sample time >= from_s at which every follower convoys on its target's trail within
// tolerance_m of r_d, all at once.
std::optional<double> all_in_range_from(const RunResult& r, double from_s, double tolerance_m) {
  for (const auto& [t, samples] : by_time(r)) {
    if (t < from_s) continue;
    bool all = true;
    int followers = 0;
    for (const DecisionSample& d : samples) {
      if (d.role == agent::Role::kLeader || d.role == agent::Role::kReturning) continue;
      ++followers;
      all &= d.role == agent::Role::kFollower && d.activity == fleet::Activity::kConvoying &&
             std::abs(d.range_error_m) <= tolerance_m;
    }
    if (all && followers > 0) return t;
  }
  return std::nullopt;
}

// Largest hull speed over samples in [from_s, to_s].
double max_speed_mps(const RunResult& r, double from_s, double to_s) {
  double top = 0.0;
  for (const auto& track : r.tracks) {
    for (const auto& s : track.samples) {
      if (s.t_s >= from_s && s.t_s <= to_s) top = std::max(top, s.speed_mps);
    }
  }
  return top;
}

// Smallest distance between two hulls over samples at or after from_s.
double min_separation_m(const RunResult& r, double from_s) {
  double least = 1e9;
  for (std::size_t i = 0; i < r.tracks.size(); ++i) {
    for (std::size_t j = i + 1; j < r.tracks.size(); ++j) {
      const auto& a = r.tracks[i].samples;
      const auto& b = r.tracks[j].samples;
      for (std::size_t k = 0; k < std::min(a.size(), b.size()); ++k) {
        if (a[k].t_s < from_s) continue;
        least = std::min(least, std::hypot(a[k].x_m - b[k].x_m, a[k].y_m - b[k].y_m));
      }
    }
  }
  return least;
}

// Halts of different lengths, during formation and after it: the fleet stops, and after the
// resume the convoy is whole again, every follower in range at once, within 90 s; a halt
// before the convoy had formed for the first time only postpones the rest of the formation.
TEST(ConvoyRun, AfterAHaltOfAnyLengthResumeReformsTheConvoy) {
  RunOptions plain;
  plain.record_decisions = true;
  const auto formed = all_in_range_from(run_convoy(stress_circuit(400.0), plain), 0.0, 4.0);
  ASSERT_TRUE(formed.has_value());
  struct Case {
    double halt_s;
    double length_s;
  };
  for (const Case c : {Case{20.0, 60.0}, Case{43.5, 33.0}, Case{43.5, 60.0}, Case{120.0, 60.0},
                       Case{60.0, 300.0}}) {
    SCOPED_TRACE("halt at " + std::to_string(c.halt_s) + " s for " + std::to_string(c.length_s) +
                 " s");
    const double resume_s = c.halt_s + c.length_s;
    RunOptions o;
    o.commands = {at(c.halt_s, fleet::GroundCommandKind::kHalt),
                  at(resume_s, fleet::GroundCommandKind::kResume)};
    o.run_full_duration = true;
    o.record_decisions = true;
    const RunResult r = run_convoy(stress_circuit(resume_s + 150.0), o);
    EXPECT_LT(max_speed_mps(r, c.halt_s + 5.0, resume_s), 0.1);
    const auto back = all_in_range_from(r, resume_s, 4.0);
    ASSERT_TRUE(back.has_value());
    EXPECT_LE(*back - resume_s, std::max(90.0, *formed - c.halt_s + 15.0));
    EXPECT_EQ(r.metrics.collisions, 0);
  }
}

TEST(ConvoyRun, HaltingOneVehicleStopsOnlyIt) {
  RunOptions o;
  o.commands = {at(150.0, fleet::GroundCommandKind::kHalt, "cal")};  // the leader
  o.run_full_duration = true;
  o.record_decisions = true;
  const RunResult r = run_convoy(stress_circuit(200.0), o);
  for (const auto& [t, samples] : by_time(r)) {
    if (t < 151.0) continue;
    for (const DecisionSample& d : samples) EXPECT_EQ(d.halted, d.vehicle == "cal") << t;
  }
  // The followers close up behind it and stop short of their targets: no collision.
  EXPECT_EQ(r.metrics.collisions, 0);
}

TEST(ConvoyRun, ReturnSendsEveryVehicleHomeWithoutCollision) {
  const mission::MissionConfig m = stress_circuit(450.0);
  RunOptions o;
  o.commands = {at(150.0, fleet::GroundCommandKind::kReturn)};
  o.run_full_duration = true;
  o.record_decisions = true;
  const RunResult r = run_convoy(m, o);
  const auto samples = by_time(r);
  const auto& last = samples.rbegin()->second;
  ASSERT_EQ(last.size(), m.vehicles.size());
  for (const DecisionSample& d : last) EXPECT_EQ(d.activity, fleet::Activity::kHome) << d.vehicle;
  for (const auto& track : r.tracks) {
    const auto start = std::find_if(m.vehicles.begin(), m.vehicles.end(),
                                    [&](const auto& v) { return v.name == track.name; });
    ASSERT_NE(start, m.vehicles.end());
    const auto& end = track.samples.back();
    EXPECT_LE(std::hypot(end.x_m - start->x_m, end.y_m - start->y_m), 5.0) << track.name;
    EXPECT_LT(end.speed_mps, 0.1) << track.name;
  }
  EXPECT_GE(min_separation_m(r, 150.0), 2.0);
}

TEST(ConvoyRun, ReturningOneVehicleClosesTheConvoyBehindIt) {
  RunOptions o;
  o.commands = {at(200.0, fleet::GroundCommandKind::kReturn, "deb")};  // k = 2
  o.run_full_duration = true;
  o.record_decisions = true;
  const RunResult r = run_convoy(stress_circuit(450.0), o);
  const auto back = all_in_range_from(r, 200.0 + 10.0, 4.0);
  ASSERT_TRUE(back.has_value());
  EXPECT_LE(*back - 200.0, 90.0);
  const auto samples = by_time(r);
  const auto& last = samples.rbegin()->second;
  for (const DecisionSample& d : last) {
    if (d.vehicle == "deb") {
      EXPECT_EQ(d.activity, fleet::Activity::kHome);
    }
    if (d.vehicle == "abe") {
      EXPECT_EQ(d.target, "eve");  // deb's follower follows deb's target
    }
  }
  EXPECT_EQ(r.metrics.collisions, 0);
}

// A follower's target dies on the trail (its autonomy killed: zero thrust, silent): the
// follower is told by the silence, gets round the dead hull without touching it and closes up
// on the vehicle ahead of it (the DDS faults test's scene, deterministic here).
// The follower behind a target that dies drives up to where it stopped, 4-5 m ahead, before
// it can tell; without a pivot it used to be boxed in there for good at some kill times (173,
// 176, 194, 200 s of every third second from 170 to 200).
TEST(ConvoyRun, AFollowerGetsPastItsDeadTargetAndClosesUpOnTheOneAhead) {
  for (const double kill_s : {176.0, 191.0, 194.0}) {
    SCOPED_TRACE("deb killed at " + std::to_string(kill_s));
    RunOptions o;
    o.failures = {{"deb", kill_s}};  // k = 2, behind eve, ahead of abe
    o.record_decisions = true;
    o.run_full_duration = true;
    const RunResult r = run_convoy(stress_circuit(kill_s + 200.0), o);
    std::optional<double> in_range_s;
    for (const auto& [t, samples] : by_time(r)) {
      if (t < kill_s + 9.0) continue;
      for (const DecisionSample& d : samples) {
        if (d.vehicle != "abe" || d.target != "eve" || in_range_s) continue;
        if (std::abs(d.range_error_m) <= 4.0) in_range_s = t;
      }
    }
    ASSERT_TRUE(in_range_s.has_value());
    EXPECT_LE(*in_range_s - kill_s, 120.0);  // 34-120 s over kills every 2 s from 170 to 200
    EXPECT_EQ(r.metrics.collisions, 0);
    EXPECT_GE(min_separation_m(r, kill_s), 1.2);
  }
}

// A network scenario on the in-memory bus: a partition cuts every message to and from the
// cut-off host for its phase (the bus counts them), the convoy comes back after the heal, and
// the runner says how long that took. The figures are floors over what the runs give now
// (2026-12-20, one lap: a middle vehicle 32 s, the leader 10.5 s, the 2/3 split 49.5 s; 38,
// 143.5 and 132.5 s before the partition fixes of 2026-12-18): a regression check. The
// partition's start time moves them by tens of seconds (docs/network.md).
TEST(ConvoyRun, PartitionScenariosCutTheLinksAndTheConvoyComesBack) {
  struct Case {
    const char* file;
    double back_within_s;
  };
  // One cut time each, so the floors sit above a chaotic spread: scripts/regroup_matrix.py
  // gives the split a median of 35 s over 16 cut times and winds (44.5 s with the 2 m guard),
  // but this cell 61.5 s (49.5 s).
  for (const Case& c : {Case{"missions/network/partition_follower.pbtxt", 36.0},
                        Case{"missions/network/partition_leader.pbtxt", 25.0},
                        Case{"missions/network/split_2_3.pbtxt", 70.0}}) {
    SCOPED_TRACE(c.file);
    RunOptions o;
    o.network = network::load_scenario(find_data_file(c.file));
    const RunResult r = run_convoy(stress_circuit(900.0), o);
    EXPECT_GT(r.bus.link_dropped, 1000u);
    EXPECT_EQ(r.metrics.collisions, 0);
    ASSERT_EQ(r.rejoins.size(), 1u);
    EXPECT_DOUBLE_EQ(r.rejoins[0].heal_s, 230.0);
    ASSERT_TRUE(r.rejoins[0].back_after_s.has_value());
    EXPECT_LE(*r.rejoins[0].back_after_s, c.back_within_s);
    EXPECT_EQ(r.chain.size(), 5u);
  }
}

// Every link cut 2 s in every 10 s: a target's reports come late, and where it may have
// stopped is in the way for a moment each time. The brake is for hulls heard, not for those
// possible stops: braking for them too left the convoy never all in range (PTIC(all) 0 against
// 0.51 without the cuts).
TEST(ConvoyRun, BurstsOfSilenceDoNotBrakeTheConvoy) {
  const mission::MissionConfig m = stress_circuit(900.0);
  RunOptions o;
  const RunResult calm = run_convoy(m, o);
  o.network = network::load_scenario(find_data_file("missions/network/bursts.pbtxt"));
  const RunResult bursts = run_convoy(m, o);
  EXPECT_GT(bursts.bus.link_dropped, 1000u);
  EXPECT_EQ(bursts.metrics.collisions, 0);
  EXPECT_GE(bursts.metrics.all_ptic, 0.4 * calm.metrics.all_ptic)
      << "lossless " << calm.metrics.all_ptic;
}

// Without a network scenario nothing is cut and no rejoin is reported.
TEST(ConvoyRun, NoScenarioNoLinkDropsNoRejoins) {
  const RunResult r = run_convoy(stress_circuit(300.0), RunOptions{});
  EXPECT_EQ(r.bus.link_dropped, 0u);
  EXPECT_TRUE(r.rejoins.empty());
}

// Crowded starts of six to eight vehicles on the stress circuit that used to collide while the
// convoy formed (two joiners merging side by side, one creeping into a hull it meant to turn
// away from): no collision, and every follower gets going.
TEST(ConvoyRun, CrowdedStartsFormWithoutCollision) {
  struct Case {
    int agents;
    std::uint64_t seed;
  };
  for (const Case c : {Case{6, 3}, Case{7, 5}, Case{7, 6}, Case{8, 7}}) {
    SCOPED_TRACE(std::to_string(c.agents) + " agents, seed " + std::to_string(c.seed));
    RunOptions o;
    o.agents = c.agents;
    o.seed = c.seed;
    o.laps = 1;
    const RunResult r =
        run_convoy(mission::load_mission(find_data_file("missions/stress_circuit.pbtxt")), o);
    EXPECT_TRUE(r.convoy_formed);
    EXPECT_EQ(r.metrics.collisions, 0);
    // One lap is mostly formation: all in range at once 0.43-0.49 of it here, 0.65 for five.
    EXPECT_GT(r.metrics.all_ptic, 0.35);
    // Each follower in range for at least 0.499 of it (7 agents, seed 6, abe) to 0.9.
    for (const auto& f : r.metrics.followers) EXPECT_GT(f.ptic, 0.45) << f.name;
  }
}

TEST(ScheduledFailure, ParsesVehicleAndTimeAndNamesBadText) {
  const ScheduledFailure f = parse_scheduled_failure("deb@191.5", "--kill");
  EXPECT_EQ(f.vehicle, "deb");
  EXPECT_DOUBLE_EQ(f.at_s, 191.5);
  for (const char* bad : {"deb", "deb@", "@3", "deb@-1", "deb@3x", "d e b@3"}) {
    EXPECT_THROW(parse_scheduled_failure(bad, "--kill"), ConfigError) << bad;
  }
  RunOptions o;
  o.failures = {{"zed", 10.0}};
  EXPECT_THROW(run_convoy(small_mission(), o), ConfigError);
}

TEST(ScheduledCommand, ParsesKindTimeAndVehicleAndNamesBadText) {
  const ScheduledCommand c = parse_scheduled_command("return@12.5:ben", "--command");
  EXPECT_EQ(c.command.kind, fleet::GroundCommandKind::kReturn);
  EXPECT_DOUBLE_EQ(c.at_s, 12.5);
  EXPECT_EQ(c.command.vehicle, "ben");
  EXPECT_TRUE(parse_scheduled_command("halt@3", "--command").command.vehicle.empty());
  for (const char* bad : {"halt", "halt@", "halt@-1", "halt@3x", "park@3", "halt@3:"}) {
    EXPECT_THROW(parse_scheduled_command(bad, "--command"), ConfigError) << bad;
  }
}

}  // namespace
}  // namespace convoy::runner
