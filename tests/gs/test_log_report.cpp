// The report of a fleet log (log_report.h): the run's window, chain, tracks and metrics.
#include "convoy/gs/log_report.h"

#include <gtest/gtest.h>

#include <algorithm>

#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <variant>
#include <vector>

#include "convoy/common/angles.h"

namespace convoy::gs {
namespace {

constexpr double kRd_m = 7.0;          // the header's ideal range
constexpr double kSpeed_mps = 1.5;     // everyone's speed
constexpr double kHeading_deg = 30.0;  // the straight line everyone drives along
constexpr double kT0_s = 10.0;         // the waypoint task's posting
constexpr double kEnd_s = 110.0;       // the leader's route complete
constexpr double kReportsUntil_s = kEnd_s + 5.0;
constexpr double kLeaderPath_m = kSpeed_mps * (kEnd_s - kT0_s);  // L_0 = 150 m
constexpr std::size_t kSamples = 201;                            // (kEnd_s - kT0_s) / 0.5 + 1

void add(FleetLog& log, const fleet::FleetMessage& message, double received_sim_s) {
  LoggedMessage m;
  m.received_sim_s = received_sim_s;
  m.message = message;
  log.messages.push_back(m);
}

fleet::Task waypoint_task(double posted_s) {
  fleet::Task t;
  t.task_id = 1;
  t.kind = fleet::TaskKind::kWaypoint;
  t.issuer = "gs";
  t.posted_s = posted_s;
  t.points = {{0.0, 0.0}, {75.0, 130.0}};
  return t;
}

fleet::Task convoy_task(std::uint32_t id, double posted_s, const std::vector<std::string>& chain) {
  fleet::Task t;
  t.task_id = id;
  t.kind = fleet::TaskKind::kConvoy;
  t.issuer = chain.back();
  t.posted_s = posted_s;
  t.target = chain.back();
  t.chain = chain;
  return t;
}

fleet::ConvoyStatus status(const std::string& vehicle, const std::string& role, bool route_complete,
                           double stamp_s) {
  fleet::ConvoyStatus s;
  s.vehicle = vehicle;
  s.role = *fleet::role_from_string(role);
  s.route_complete = route_complete;
  s.stamp_s = stamp_s;
  return s;
}

fleet::NodeReport report(const std::string& vehicle, double x_m, double y_m, double heading_deg,
                         double speed_mps, double stamp_s) {
  fleet::NodeReport n;
  n.vehicle = vehicle;
  n.x_m = x_m;
  n.y_m = y_m;
  n.heading_deg = heading_deg;
  n.speed_mps = speed_mps;
  n.stamp_s = stamp_s;
  n.role = fleet::Role::kFollower;
  return n;
}

convoy::log::LogHeader header(int vehicles) {
  convoy::log::LogHeader h;
  h.set_mission("synthetic");
  set_header_policy(h, behaviours::Policy::kPd);
  h.set_ideal_range_m(kRd_m);
  h.set_vehicles(vehicles);
  h.set_seed(42);
  h.set_warp(4.0);
  return h;
}

// A run along one straight line: `names[j]` drives behind_m[j] behind the leader (names[0],
// behind_m[0] = 0), everyone at kSpeed_mps on kHeading_deg, with node reports every 0.5 s from
// the waypoint task's posting to past the route's completion. Convoy tasks grow the chain to
// `names`; statuses before kEnd_s do not complete the route (one is a follower's).
FleetLog straight_run(const std::vector<std::string>& names, const std::vector<double>& behind_m,
                      int vehicles) {
  FleetLog log;
  log.header = header(vehicles);
  add(log, waypoint_task(kT0_s), kT0_s);
  std::vector<std::string> chain;
  for (std::size_t j = 0; j < names.size(); ++j) {
    chain.push_back(names[j]);
    add(log, convoy_task(static_cast<std::uint32_t>(j + 2), kT0_s + 0.25, chain), kT0_s + 0.25);
  }
  add(log, convoy_task(9, kT0_s + 0.25, {names[0], names[1]}), kT0_s + 0.25);  // a shorter one
  const double east = std::sin(deg_to_rad(kHeading_deg));
  const double north = std::cos(deg_to_rad(kHeading_deg));
  for (int i = 0; kT0_s + 0.5 * i <= kReportsUntil_s; ++i) {
    const double t = kT0_s + 0.5 * i;
    for (std::size_t j = 0; j < names.size(); ++j) {
      const double s = kSpeed_mps * (t - kT0_s) - behind_m[j];
      add(log, report(names[j], s * east, s * north, kHeading_deg, kSpeed_mps, t), t);
    }
    if (t == 50.0) add(log, status(names[0], "leader", false, t), t);
    if (t == 60.0) add(log, status(names[1], "follower", false, t), t);
    if (t == kEnd_s) add(log, status(names[0], "leader", true, t), t);
    if (t == kEnd_s + 2.0) add(log, status(names[0], "leader", true, t), t);
  }
  return log;
}

TEST(LogReport, HeaderAndWindowFromTheWaypointTaskToTheRouteComplete) {
  const metrics::RunResult r =
      report_from_log(straight_run({"a", "b", "c"}, {0.0, kRd_m, 2.0 * kRd_m}, 3));
  EXPECT_EQ(r.policy, behaviours::Policy::kPd);
  EXPECT_EQ(r.agents, 3);
  EXPECT_EQ(r.seed, 42u);
  EXPECT_DOUBLE_EQ(r.ideal_range_m, kRd_m);
  EXPECT_DOUBLE_EQ(r.sim_seconds, kEnd_s);
  EXPECT_DOUBLE_EQ(r.wall_seconds, kEnd_s / 4.0);  // from the header's warp
  for (const metrics::VehicleTrack& track : r.tracks) {
    ASSERT_EQ(track.samples.size(), kSamples) << track.name;
    EXPECT_DOUBLE_EQ(track.samples.front().t_s, kT0_s);
    EXPECT_DOUBLE_EQ(track.samples.back().t_s, kEnd_s);
  }
}

// Stamps that span more than any run (a corrupt or hostile file) are refused, not sampled
// until memory runs out.
TEST(LogReport, ALogSpanningMoreThanAnyRunIsRefused) {
  FleetLog log;  // no task and no route complete: the window is the reports' own
  log.header = header(2);
  add(log, report("a", 0.0, 0.0, kHeading_deg, kSpeed_mps, 1.0), 1.0);
  add(log, report("b", 0.0, 7.0, kHeading_deg, kSpeed_mps, 1.0), 1.0);
  add(log, report("a", 0.0, 0.0, kHeading_deg, kSpeed_mps, 1e12), 1e12);
  try {
    report_from_log(log);
    FAIL() << "expected a runtime_error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("more than any run"), std::string::npos) << e.what();
  }
}

// Stamps too large for the sample period's bits (t + 0.5 == t) sample once and end, not loop
// for ever (a fuzzed log found that); a chain naming a vehicle twice is no convoy's chain.
TEST(LogReport, HugeStampsSampleOnceAndAChainNamingAVehicleTwiceIsPassedOver) {
  FleetLog log;
  log.header = header(1);
  add(log, report("a", 0.0, 0.0, kHeading_deg, kSpeed_mps, 1.7e38), 1.0);
  const metrics::RunResult r = report_from_log(log);
  ASSERT_EQ(r.tracks.size(), 1u);
  EXPECT_EQ(r.tracks[0].samples.size(), 1u);

  FleetLog twice = straight_run({"a", "b"}, {0.0, kRd_m}, 2);
  add(twice, convoy_task(20, kT0_s + 1.0, {"a", "b", "a"}), kT0_s + 1.0);
  const metrics::RunResult t = report_from_log(twice);
  EXPECT_EQ(t.chain, (std::vector<std::string>{"a", "b"}));
  EXPECT_EQ(t.tracks.size(), 2u);
}

TEST(LogReport, LongestConvoyChainGivesTheOrderAndTheTracks) {
  const metrics::RunResult r =
      report_from_log(straight_run({"a", "b", "c"}, {0.0, kRd_m, 2.0 * kRd_m}, 3));
  EXPECT_EQ(r.chain, (std::vector<std::string>{"a", "b", "c"}));
  EXPECT_TRUE(r.convoy_formed);
  ASSERT_EQ(r.tracks.size(), 3u);
  EXPECT_EQ(r.tracks[0].name, "a");
  EXPECT_EQ(r.tracks[1].name, "b");
  EXPECT_EQ(r.tracks[2].name, "c");
  // The tracks are the node reports: b is r_d behind a along the line at the end.
  const metrics::TrackSample& a = r.tracks[0].samples.back();
  const metrics::TrackSample& b = r.tracks[1].samples.back();
  EXPECT_NEAR(std::hypot(a.x_m, a.y_m), kLeaderPath_m, 1e-9);
  EXPECT_NEAR(std::hypot(a.x_m - b.x_m, a.y_m - b.y_m), kRd_m, 1e-9);
  EXPECT_DOUBLE_EQ(b.heading_deg, kHeading_deg);
  EXPECT_DOUBLE_EQ(b.speed_mps, kSpeed_mps);
}

TEST(LogReport, FollowersExactlyRdBehindOnTheTrailAreAlwaysInRange) {
  const metrics::RunResult r =
      report_from_log(straight_run({"a", "b", "c"}, {0.0, kRd_m, 2.0 * kRd_m}, 3));
  const metrics::ConvoyMetrics& m = r.metrics;
  ASSERT_EQ(m.followers.size(), 2u);
  EXPECT_NEAR(m.leader_path_length_m, kLeaderPath_m, 1e-9);
  for (std::size_t f = 0; f < 2; ++f) {
    const metrics::FollowerMetrics& fm = m.followers[f];
    const double k = static_cast<double>(f + 1);
    EXPECT_EQ(fm.k, static_cast<int>(f + 1));
    EXPECT_EQ(fm.name, r.chain[f + 1]);
    // r_e = 0 at every sample (the trail runs back from the leader's start along its heading).
    EXPECT_DOUBLE_EQ(fm.ptic, 1.0) << fm.name;
    EXPECT_NEAR(fm.max_abs_range_error_m, 0.0, 1e-9) << fm.name;
    EXPECT_NEAR(fm.mean_abs_speed_error_mps, 0.0, 1e-9) << fm.name;
    // Eq. 5 with L_k = L_0 (same speed, same time): I_s,k = 1 - k r_d / L_0 (0.953, 0.907).
    EXPECT_NEAR(fm.path_length_m, kLeaderPath_m, 1e-9) << fm.name;
    EXPECT_NEAR(fm.I_s, 1.0 - k * kRd_m / kLeaderPath_m, 1e-12) << fm.name;
    EXPECT_DOUBLE_EQ(fm.I_t, 1.0) << fm.name;  // nobody turned
  }
  EXPECT_DOUBLE_EQ(m.all_ptic, 1.0);
  EXPECT_NEAR(m.all_I_s, 1.0 - 1.5 * kRd_m / kLeaderPath_m, 1e-12);
  EXPECT_EQ(m.collisions, 0);
  EXPECT_NEAR(m.min_separation_m, kRd_m, 1e-9);
  EXPECT_EQ(m.times_s.size(), kSamples);
}

TEST(LogReport, FollowerLaggingTenMetresBeyondRdIsNeverInRange) {
  // b lags r_d + 10 m behind a; c keeps r_d behind b.
  const metrics::RunResult r =
      report_from_log(straight_run({"a", "b", "c"}, {0.0, kRd_m + 10.0, 2.0 * kRd_m + 10.0}, 3));
  const metrics::ConvoyMetrics& m = r.metrics;
  ASSERT_EQ(m.followers.size(), 2u);
  EXPECT_EQ(m.followers[0].name, "b");
  EXPECT_DOUBLE_EQ(m.followers[0].ptic, 0.0);
  EXPECT_NEAR(m.followers[0].mean_abs_range_error_m, 10.0, 1e-9);
  EXPECT_NEAR(m.followers[0].max_abs_range_error_m, 10.0, 1e-9);
  EXPECT_EQ(m.followers[1].name, "c");
  EXPECT_DOUBLE_EQ(m.followers[1].ptic, 1.0);
  EXPECT_DOUBLE_EQ(m.all_ptic, 0.0);
  EXPECT_EQ(m.collisions, 0);
  EXPECT_NEAR(m.min_separation_m, kRd_m, 1e-9);  // b to c
}

TEST(LogReport, VehicleOutsideTheChainIsTrackedLastAndTheConvoyIsNotFormed) {
  FleetLog log = straight_run({"a", "b", "c"}, {0.0, kRd_m, 2.0 * kRd_m}, 4);
  for (int i = 0; kT0_s + 0.5 * i <= kReportsUntil_s; ++i) {
    const double t = kT0_s + 0.5 * i;
    add(log, report("aaa", -50.0, 0.0, 0.0, 0.0, t), t);  // sorts first by name, not placed
  }
  const metrics::RunResult r = report_from_log(log);
  EXPECT_FALSE(r.convoy_formed);  // 3 in the chain of 4 vehicles
  ASSERT_EQ(r.tracks.size(), 4u);
  EXPECT_EQ(r.tracks[0].name, "a");
  EXPECT_EQ(r.tracks[1].name, "b");
  EXPECT_EQ(r.tracks[2].name, "c");
  EXPECT_EQ(r.tracks[3].name, "aaa");
  EXPECT_EQ(r.tracks[3].samples.size(), kSamples);
  EXPECT_EQ(r.metrics.followers.size(), 2u);  // the chain only
  EXPECT_NEAR(r.metrics.min_separation_m, kRd_m, 1e-9);
}

TEST(LogReport, ChainVehicleWithoutNodeReportsLeavesTheConvoyUnformedAndUnmeasured) {
  FleetLog log = straight_run({"a", "b"}, {0.0, kRd_m}, 3);
  add(log, convoy_task(20, kT0_s + 1.0, {"a", "b", "c"}), kT0_s + 1.0);  // c never reports
  const metrics::RunResult r = report_from_log(log);
  EXPECT_EQ(r.chain, (std::vector<std::string>{"a", "b", "c"}));
  EXPECT_FALSE(r.convoy_formed);
  ASSERT_EQ(r.tracks.size(), 3u);
  EXPECT_TRUE(r.tracks[2].samples.empty());
  EXPECT_TRUE(r.metrics.followers.empty());
}

TEST(LogReport, TracksAreResampledLinearlyWithHeadingsAlongTheShorterArc) {
  FleetLog log;
  log.header = header(1);
  add(log, waypoint_task(0.0), 0.0);
  add(log, report("a", 0.0, 0.0, 350.0, 1.0, 0.0), 0.0);
  add(log, report("a", 1.0, 2.0, 10.0, 2.0, 1.0), 1.0);
  add(log, report("a", 2.0, 2.0, 30.0, 2.0, 2.0), 2.0);
  const metrics::RunResult r = report_from_log(log);  // no route complete: ends at 2 s
  EXPECT_DOUBLE_EQ(r.sim_seconds, 2.0);
  ASSERT_EQ(r.tracks.size(), 1u);
  const std::vector<metrics::TrackSample>& s = r.tracks[0].samples;
  ASSERT_EQ(s.size(), 5u);
  EXPECT_DOUBLE_EQ(s[1].t_s, 0.5);
  EXPECT_DOUBLE_EQ(s[1].x_m, 0.5);
  EXPECT_DOUBLE_EQ(s[1].y_m, 1.0);
  EXPECT_NEAR(s[1].heading_deg, 0.0, 1e-9);  // 350 -> 10 through north, not through 180
  EXPECT_DOUBLE_EQ(s[1].speed_mps, 1.5);
  EXPECT_DOUBLE_EQ(s[3].x_m, 1.5);
  EXPECT_DOUBLE_EQ(s[3].heading_deg, 20.0);
  EXPECT_DOUBLE_EQ(s[4].x_m, 2.0);
  EXPECT_FALSE(r.convoy_formed);  // one vehicle is no convoy
}

TEST(LogReport, LogWithoutNodeReportsThrows) {
  FleetLog log;
  log.header = header(3);
  add(log, waypoint_task(kT0_s), kT0_s);
  add(log, convoy_task(2, kT0_s, {"a", "b"}), kT0_s);
  add(log, status("a", "leader", true, kEnd_s), kEnd_s);
  try {
    report_from_log(log);
    FAIL() << "expected std::runtime_error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("node report"), std::string::npos) << e.what();
  }
  EXPECT_THROW(report_from_log(FleetLog{}), std::runtime_error);
}

// A ground station started after another posted the task logs no waypoint task: the run then
// starts at the first node report.
TEST(LogReport, LogWithoutAWaypointTaskStartsAtTheFirstNodeReport) {
  FleetLog log = straight_run({"a", "b"}, {0.0, kRd_m}, 2);
  std::erase_if(log.messages, [](const LoggedMessage& m) {
    const auto* t = std::get_if<fleet::Task>(&m.message);
    return t != nullptr && t->kind == fleet::TaskKind::kWaypoint;
  });
  double first_report_s = 1e9;
  for (const LoggedMessage& m : log.messages) {
    if (const auto* n = std::get_if<fleet::NodeReport>(&m.message)) {
      first_report_s = std::min(first_report_s, n->stamp_s);
    }
  }
  const metrics::RunResult r = report_from_log(log);
  EXPECT_TRUE(r.convoy_formed);
  ASSERT_FALSE(r.tracks.empty());
  ASSERT_FALSE(r.tracks.front().samples.empty());
  EXPECT_DOUBLE_EQ(r.tracks.front().samples.front().t_s, first_report_s);
}

}  // namespace
}  // namespace convoy::gs

namespace convoy::gs {
namespace {

fleet::ConvoyStatus status_of(const std::string& vehicle, fleet::Role role,
                              const std::string& target, int rank, double stamp_s) {
  fleet::ConvoyStatus s;
  s.vehicle = vehicle;
  s.role = role;
  s.target = target;
  s.rank = rank;
  s.stamp_s = stamp_s;
  return s;
}

// Statuses every second: a > b > c up to t = 20, then a > c > b (b cut off, back at the tail).
std::vector<fleet::ConvoyStatus> reforming_statuses() {
  std::vector<fleet::ConvoyStatus> out;
  for (int t = 0; t <= 40; ++t) {
    const bool later = t > 20;
    out.push_back(status_of("a", fleet::Role::kLeader, "", 0, t));
    out.push_back(status_of("b", fleet::Role::kFollower, later ? "c" : "a", later ? 2 : 1, t));
    out.push_back(status_of("c", fleet::Role::kFollower, later ? "a" : "b", later ? 1 : 2, t));
  }
  return out;
}

TEST(LogReportOrderChanges, AnOrderThatLastsIsAChangeAfterTheChainFormed) {
  const auto changes = order_changes(reforming_statuses(), {"a", "b", "c"});
  ASSERT_EQ(changes.size(), 1u);
  EXPECT_DOUBLE_EQ(changes[0].t_s, 21.0);
  EXPECT_EQ(changes[0].order, (std::vector<std::size_t>{0, 2, 1}));
}

TEST(LogReportOrderChanges, ABriefOrderAStaleStatusAndTheFormingAreNoChange) {
  std::vector<fleet::ConvoyStatus> s;
  // Forming: a alone, then a > b, then a > b > c: no change, the task's chain takes over.
  s.push_back(status_of("a", fleet::Role::kLeader, "", 0, 0.0));
  s.push_back(status_of("b", fleet::Role::kFollower, "a", 1, 1.0));
  s.push_back(status_of("c", fleet::Role::kFollower, "b", 2, 2.0));
  // c reports a for one second only, then b again: too brief.
  s.push_back(status_of("c", fleet::Role::kFollower, "a", 1, 3.0));
  s.push_back(status_of("c", fleet::Role::kFollower, "b", 2, 4.0));
  s.push_back(status_of("a", fleet::Role::kLeader, "", 0, 5.0));
  s.push_back(status_of("b", fleet::Role::kFollower, "a", 1, 6.0));
  EXPECT_TRUE(order_changes(s, {"a", "b", "c"}).empty());
  // b falls silent: its status goes stale after 5 s and the order is a alone, lasting.
  s.push_back(status_of("a", fleet::Role::kLeader, "", 0, 12.0));
  s.push_back(status_of("c", fleet::Role::kFollower, "b", 2, 12.5));
  s.push_back(status_of("a", fleet::Role::kLeader, "", 0, 15.0));
  const auto changes = order_changes(s, {"a", "b", "c"});
  ASSERT_EQ(changes.size(), 1u);
  EXPECT_EQ(changes[0].order, (std::vector<std::size_t>{0}));
}

TEST(LogReportOrderChanges, AConvoyHeardAgainInFullAfterNoLeaderWasHeardIsAChangeBack) {
  // The ground station hears no leader for a while (it was cut off with part of the fleet),
  // then the whole convoy again in its first order: both are changes.
  std::vector<fleet::ConvoyStatus> s;
  for (int t = 0; t <= 30; ++t) {
    const bool silent = t > 10 && t <= 20;
    if (!silent) s.push_back(status_of("a", fleet::Role::kLeader, "", 0, t));
    s.push_back(status_of("b", fleet::Role::kFollower, "a", 1, t));
  }
  const auto changes = order_changes(s, {"a", "b"});
  ASSERT_EQ(changes.size(), 2u);
  EXPECT_TRUE(changes[0].order.empty());
  EXPECT_DOUBLE_EQ(changes[1].t_s, 21.0);
  EXPECT_EQ(changes[1].order, (std::vector<std::size_t>{0, 1}));
}

}  // namespace
}  // namespace convoy::gs
