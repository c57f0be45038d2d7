// The map's frames: what the board heard, in convoy order, with silence, PTIC so far, and the
// same frames from a log replayed as the live server makes.

#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

#include "convoy/gs/map_frame.h"

namespace convoy::gs {
namespace {

fleet::ConvoyStatus status(const std::string& name, fleet::Role role, int rank,
                           const std::string& target, bool in_range, double t_s) {
  fleet::ConvoyStatus s;
  s.vehicle = name;
  s.role = role;
  s.rank = rank;
  s.target = target;
  s.in_range = in_range;
  s.activity =
      role == fleet::Role::kFollower ? fleet::Activity::kConvoying : fleet::Activity::kLeading;
  s.range_error_m = in_range ? 0.5 : 6.0;
  s.stamp_s = t_s;
  return s;
}

fleet::NodeReport report(const std::string& name, double x, double y, double t_s) {
  return fleet::NodeReport{name, x, y, 90.0, 1.2, t_s, fleet::Role::kFollower};
}

TEST(MapFrame, VehiclesInConvoyOrderWithPoseStatusAndSilence) {
  StatusBoard board;
  board.update(status("cal", fleet::Role::kFollower, 2, "abe", false, 10.0));
  board.update(status("abe", fleet::Role::kFollower, 1, "ben", true, 10.0));
  board.update(status("ben", fleet::Role::kLeader, 0, "", false, 10.0));
  board.update(report("abe", 5.0, -3.0, 10.0));
  board.update(report("dan", 1.0, 1.0, 2.0));  // heard once, long ago, never a status

  const MapFrame f = make_frame(board, 10.5, 5.0);
  ASSERT_EQ(f.vehicles.size(), 4u);
  EXPECT_EQ(f.chain, (std::vector<std::string>{"ben", "abe", "cal"}));
  EXPECT_EQ(f.vehicles[0].name, "ben");
  EXPECT_EQ(f.vehicles[3].name, "dan");
  const MapVehicle& abe = f.vehicles[1];
  EXPECT_TRUE(abe.has_pose);
  EXPECT_DOUBLE_EQ(abe.x_m, 5.0);
  EXPECT_EQ(abe.target, "ben");
  EXPECT_TRUE(abe.in_range);
  EXPECT_EQ(abe.state, "convoying");
  EXPECT_FALSE(abe.silent);
  EXPECT_FALSE(f.vehicles[0].has_pose);  // ben: a status, no node report
  const MapVehicle& dan = f.vehicles[3];
  EXPECT_FALSE(dan.has_status);
  EXPECT_EQ(dan.role, "follower");  // from its node report
  EXPECT_TRUE(dan.silent);
  EXPECT_DOUBLE_EQ(dan.last_heard_s, 2.0);
}

TEST(MapFrame, PticCountsFromTheFirstConvoyFrameAndNeedsEveryFollowerInRange) {
  PticCounter ptic;
  StatusBoard board;
  board.update(report("abe", 0, 0, 0.0));
  MapFrame idle = make_frame(board, 0.0, 5.0);
  ptic.count(idle);
  EXPECT_FALSE(idle.ptic.has_value());  // no convoy yet: not counted

  board.update(status("ben", fleet::Role::kLeader, 0, "", false, 1.0));
  board.update(status("abe", fleet::Role::kFollower, 1, "ben", false, 1.0));
  board.update(status("cal", fleet::Role::kFollower, 2, "abe", true, 1.0));
  MapFrame one_out = make_frame(board, 1.0, 5.0);
  ptic.count(one_out);
  EXPECT_DOUBLE_EQ(*one_out.ptic, 0.0);

  board.update(status("abe", fleet::Role::kFollower, 1, "ben", true, 2.0));
  MapFrame all_in = make_frame(board, 2.0, 5.0);
  ptic.count(all_in);
  EXPECT_DOUBLE_EQ(*all_in.ptic, 0.5);

  // A follower gone silent is not in range, whatever it said last.
  MapFrame later = make_frame(board, 20.0, 5.0);
  ptic.count(later);
  EXPECT_NEAR(*later.ptic, 1.0 / 3.0, 1e-12);
}

TEST(MapFrame, ReplayMakesAFrameEveryStepWithThePticSoFar) {
  FleetLog log;
  log.messages.push_back({0.0, status("ben", fleet::Role::kLeader, 0, "", false, 0.0)});
  log.messages.push_back({0.2, status("abe", fleet::Role::kFollower, 1, "ben", true, 0.2)});
  log.messages.push_back({0.3, report("abe", 1.0, 2.0, 0.3)});
  log.messages.push_back({1.6, report("abe", 2.0, 2.0, 1.6)});
  const std::vector<MapFrame> frames = replay_frames(log, 0.5, 5.0);
  ASSERT_EQ(frames.size(), 5u);  // 0, 0.5, 1.0, 1.5 and the end
  EXPECT_DOUBLE_EQ(frames[0].t_s, 0.0);
  EXPECT_TRUE(frames[0].vehicles.empty());  // a frame shows what came before its time
  EXPECT_DOUBLE_EQ(frames[1].vehicles[1].x_m, 1.0);
  EXPECT_DOUBLE_EQ(frames[4].vehicles[1].x_m, 2.0);
  EXPECT_DOUBLE_EQ(*frames[4].ptic, 1.0);
  EXPECT_THROW(replay_frames(log, 0.0, 5.0), std::invalid_argument);
  EXPECT_TRUE(replay_frames(FleetLog{}, 0.5, 5.0).empty());
}

// A hostile log: receive times too large for the step's bits (t + step == t), a span of more
// frames, or more vehicle entries than any run are refused, not made until memory ends.
TEST(MapFrame, ReplayIsBoundedOnHostileReceiveTimes) {
  FleetLog huge;
  huge.messages.push_back({1.7e38, report("abe", 1.0, 2.0, 0.3)});
  huge.messages.push_back({1.7e38, report("abe", 2.0, 2.0, 0.4)});
  EXPECT_THROW(replay_frames(huge, 0.5, 5.0), std::runtime_error);

  FleetLog wide;
  wide.messages.push_back({0.0, report("abe", 1.0, 2.0, 0.0)});
  wide.messages.push_back({1e12, report("abe", 2.0, 2.0, 1e12)});
  try {
    replay_frames(wide, 0.5, 5.0);
    FAIL() << "expected a runtime_error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("more than 100000 frames"), std::string::npos) << e.what();
  }

  FleetLog crowded;  // 20 vehicles over 60 000 frames: 1.2 million entries
  for (int v = 0; v < 20; ++v) {
    crowded.messages.push_back({0.0, report("v" + std::to_string(v), 0.0, 0.0, 0.0)});
  }
  crowded.messages.push_back({30000.0, report("v0", 0.0, 0.0, 30000.0)});
  EXPECT_THROW(replay_frames(crowded, 0.5, 5.0), std::runtime_error);
}

TEST(MapFrame, RouteComesFromTheWaypointTaskOnly) {
  fleet::Task t;
  t.kind = fleet::TaskKind::kWaypoint;
  t.points = {{1, 2}, {3, 4}};
  ASSERT_TRUE(route_of(t).has_value());
  EXPECT_EQ(route_of(t)->size(), 2u);
  t.kind = fleet::TaskKind::kConvoy;
  EXPECT_FALSE(route_of(t).has_value());
  EXPECT_FALSE(route_of(report("abe", 0, 0, 0)).has_value());
}

TEST(MapFrame, JsonIsCompactAndLeavesOutWhatWasNotHeard) {
  StatusBoard board;
  board.update(report("abe", 1.23456, -7.891, 3.0));
  const nlohmann::json j = frame_to_json(make_frame(board, 3.0, 5.0));
  ASSERT_EQ(j["vehicles"].size(), 1u);
  const auto& v = j["vehicles"][0];
  EXPECT_DOUBLE_EQ(v["x"].get<double>(), 1.23);
  EXPECT_DOUBLE_EQ(v["y"].get<double>(), -7.89);
  EXPECT_FALSE(v.contains("k"));  // no status heard
  EXPECT_TRUE(j["ptic"].is_null());
}

}  // namespace
}  // namespace convoy::gs
