// End-to-end: whole missions through the deterministic runner (agents, hulls, in-memory bus).
#include "convoy/runner/convoy_run.h"

#include <gtest/gtest.h>

#include <algorithm>

#include "convoy/common/validation.h"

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

}  // namespace
}  // namespace convoy::runner
