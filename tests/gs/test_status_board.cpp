// The ground station's status board (status_board.h): newest samples win, and the table's rows.
#include "convoy/gs/status_board.h"

#include <gtest/gtest.h>

#include <cstddef>
#include <sstream>
#include <string>
#include <vector>

namespace convoy::gs {
namespace {

fleet::ConvoyStatus status(const std::string& vehicle, const std::string& role, int rank,
                           double stamp_s) {
  fleet::ConvoyStatus s;
  s.vehicle = vehicle;
  s.role = *fleet::role_from_string(role);
  s.rank = rank;
  s.stamp_s = stamp_s;
  s.activity = role == "leader"     ? fleet::Activity::kLeading
               : role == "follower" ? fleet::Activity::kConvoying
                                    : fleet::Activity::kIdle;
  return s;
}

fleet::ConvoyStatus follower(const std::string& vehicle, int rank, const std::string& target,
                             double stamp_s) {
  fleet::ConvoyStatus s = status(vehicle, "follower", rank, stamp_s);
  s.target = target;
  return s;
}

fleet::NodeReport report(const std::string& vehicle, double speed_mps, double stamp_s) {
  fleet::NodeReport r;
  r.vehicle = vehicle;
  r.speed_mps = speed_mps;
  r.stamp_s = stamp_s;
  return r;
}

std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) out.push_back(line);
  return out;
}

// The table row of `vehicle` (the line whose first word it is); empty if none.
std::string row(const std::string& table, const std::string& vehicle) {
  for (const std::string& line : lines(table)) {
    if (line.rfind(vehicle + " ", 0) == 0) return line;
  }
  return {};
}

std::vector<std::string> words(const std::string& line) {
  std::vector<std::string> out;
  std::istringstream in(line);
  for (std::string w; in >> w;) out.push_back(w);
  return out;
}

// The fields of a row whose vehicle has a target: vehicle, role, k, target, state, r_e, u_e,
// speed, queue, in, then the heard column's words.
constexpr std::size_t kState = 4, kRangeError = 5, kSpeedError = 6, kSpeed = 7, kQueue = 8, kIn = 9,
                      kHeard = 10;

std::string summary(const std::string& table) {
  const std::vector<std::string> all = lines(table);
  return all.empty() ? std::string() : all.back();
}

TEST(StatusBoard, NewerStatusReplacesAndOlderIsIgnored) {
  StatusBoard board;
  fleet::ConvoyStatus first = follower("abe", 1, "cat", 5.0);
  first.queue_length = 10;
  board.update(first);
  fleet::ConvoyStatus older = follower("abe", 2, "dan", 3.0);
  older.queue_length = 20;
  board.update(older);
  ASSERT_NE(board.status("abe"), nullptr);
  EXPECT_EQ(board.status("abe")->rank, 1);
  EXPECT_EQ(board.status("abe")->target, "cat");
  EXPECT_EQ(board.status("abe")->queue_length, 10);
  fleet::ConvoyStatus newer = follower("abe", 3, "eve", 7.5);
  newer.queue_length = 30;
  board.update(newer);
  EXPECT_EQ(board.status("abe")->rank, 3);
  EXPECT_EQ(board.status("abe")->target, "eve");
  EXPECT_EQ(board.status("abe")->queue_length, 30);
  EXPECT_DOUBLE_EQ(board.status("abe")->stamp_s, 7.5);
}

TEST(StatusBoard, NewerNodeReportReplacesAndOlderIsIgnored) {
  StatusBoard board;
  board.update(follower("abe", 1, "cat", 1.0));
  board.update(report("abe", 1.25, 8.0));
  board.update(report("abe", 0.5, 6.0));  // older: ignored
  EXPECT_EQ(words(row(board.render(8.0), "abe")).at(kSpeed), "1.25");
  EXPECT_DOUBLE_EQ(board.last_heard_s("abe").value(), 8.0);
  board.update(report("abe", 1.75, 9.0));
  EXPECT_EQ(words(row(board.render(9.0), "abe")).at(kSpeed), "1.75");
  EXPECT_DOUBLE_EQ(board.last_heard_s("abe").value(), 9.0);
}

TEST(StatusBoard, OtherMessagesAreIgnored) {
  StatusBoard board;
  fleet::Bid bid;
  bid.bidder = "abe";
  bid.stamp_s = 1.0;
  board.update(bid);
  fleet::TrajectoryPoint point;
  point.sender = "abe";
  board.update(point);
  EXPECT_EQ(board.vehicles(), 0u);
  EXPECT_TRUE(board.names().empty());
  EXPECT_FALSE(board.last_heard_s("abe").has_value());
}

TEST(StatusBoard, NamesCoverVehiclesSeenByStatusOnlyOrNodeReportOnly) {
  StatusBoard board;
  board.update(status("cat", "leader", 0, 1.0));  // status only
  board.update(report("abe", 1.0, 1.0));          // node report only
  board.update(follower("bob", 1, "cat", 1.0));   // both
  board.update(report("bob", 1.0, 1.0));
  EXPECT_EQ(board.names(), (std::vector<std::string>{"abe", "bob", "cat"}));
  EXPECT_EQ(board.vehicles(), 3u);
  EXPECT_EQ(board.status("abe"), nullptr);  // heard, but no status
  ASSERT_NE(board.status("cat"), nullptr);
  EXPECT_EQ(board.status("cat")->role, fleet::Role::kLeader);
  EXPECT_EQ(board.status("zed"), nullptr);
}

TEST(StatusBoard, LastHeardIsTheNewerOfStatusAndNodeReport) {
  StatusBoard board;
  board.update(follower("abe", 1, "cat", 10.0));
  board.update(report("abe", 1.0, 12.0));
  EXPECT_DOUBLE_EQ(board.last_heard_s("abe").value(), 12.0);
  board.update(status("cat", "leader", 0, 15.0));
  board.update(report("cat", 1.0, 12.0));
  EXPECT_DOUBLE_EQ(board.last_heard_s("cat").value(), 15.0);
  board.update(report("dan", 1.0, 4.0));  // node report only
  EXPECT_DOUBLE_EQ(board.last_heard_s("dan").value(), 4.0);
  board.update(status("eve", "idle", 0, 6.0));  // status only
  EXPECT_DOUBLE_EQ(board.last_heard_s("eve").value(), 6.0);
  EXPECT_FALSE(board.last_heard_s("zed").has_value());
}

TEST(StatusBoard, RowsAreInConvoyOrderThenTheRestByName) {
  StatusBoard board;
  // Names sort the other way from the convoy: cat leads, bob then abe follow.
  board.update(follower("abe", 2, "bob", 1.0));
  board.update(status("ann", "idle", 0, 1.0));
  board.update(follower("bob", 1, "cat", 1.0));
  board.update(status("cat", "leader", 0, 1.0));
  board.update(report("zed", 1.0, 1.0));  // no status at all
  fleet::ConvoyStatus home = status("amy", "returning", 3, 1.0);
  home.activity = fleet::Activity::kHome;
  board.update(home);
  const std::vector<std::string> all = lines(board.render(1.0));
  ASSERT_EQ(all.size(), 2u + 6u + 1u);  // title, column heads, rows, summary
  EXPECT_EQ(all[0], "sim t = 1.0 s, 6 vehicles");
  EXPECT_EQ(words(all[1]).front(), "vehicle");
  std::vector<std::string> order;
  for (std::size_t i = 2; i + 1 < all.size(); ++i) order.push_back(words(all[i]).front());
  EXPECT_EQ(order, (std::vector<std::string>{"cat", "bob", "abe", "amy", "ann", "zed"}));
}

TEST(StatusBoard, VehicleWithoutStatusShowsQuestionMarksAndItsSpeed) {
  StatusBoard board;
  board.update(report("zed", 1.5, 2.0));
  EXPECT_EQ(words(row(board.render(2.0), "zed")),
            (std::vector<std::string>{"zed", "?", "-", "?", "-", "-", "1.50", "-", "-", "now"}));
}

TEST(StatusBoard, JoiningFollowerShowsNoRangeFiguresAndCountsAsJoining) {
  StatusBoard board;
  board.update(status("cat", "leader", 0, 1.0));
  fleet::ConvoyStatus joining = follower("bob", 1, "cat", 1.0);
  joining.activity = fleet::Activity::kJoining;
  joining.in_range = true;  // its flag and r_e look fine, but it is not on the trail yet
  joining.range_error_m = 0.1;
  joining.speed_error_mps = 0.05;
  joining.queue_length = 4;
  board.update(joining);
  const std::string table = board.render(1.0);
  const std::vector<std::string> w = words(row(table, "bob"));
  ASSERT_GT(w.size(), kHeard);
  EXPECT_EQ(w[1], "follower");
  EXPECT_EQ(w[2], "1");
  EXPECT_EQ(w[3], "cat");
  EXPECT_EQ(w.at(kState), "joining");
  EXPECT_EQ(w.at(kRangeError), "-");
  EXPECT_EQ(w.at(kSpeedError), "-");
  EXPECT_EQ(w.at(kSpeed), "-");  // no node report
  EXPECT_EQ(w.at(kQueue), "4");
  EXPECT_EQ(w.at(kIn), "-");
  EXPECT_EQ(summary(table), "followers in range: 0 of 1 (1 joining)");
}

TEST(StatusBoard, ConvoyingFollowerShowsErrorsToTwoDecimalsAndInRange) {
  StatusBoard board;
  board.update(status("cat", "leader", 0, 1.0));
  fleet::ConvoyStatus near = follower("bob", 1, "cat", 1.0);
  near.range_error_m = 1.234;
  near.speed_error_mps = -0.567;
  near.in_range = true;
  near.queue_length = 12;
  board.update(near);
  fleet::ConvoyStatus far = follower("abe", 2, "bob", 1.0);
  far.range_error_m = -5.5;
  far.speed_error_mps = 0.25;
  far.in_range = false;
  board.update(far);
  board.update(report("bob", 1.2, 1.0));
  const std::string table = board.render(1.0);
  EXPECT_EQ(words(row(table, "bob")),
            (std::vector<std::string>{"bob", "follower", "1", "cat", "convoying", "1.23", "-0.57",
                                      "1.20", "12", "yes", "now"}));
  const std::vector<std::string> w = words(row(table, "abe"));
  ASSERT_GT(w.size(), kIn);
  EXPECT_EQ(w.at(kState), "convoying");
  EXPECT_EQ(w.at(kRangeError), "-5.50");
  EXPECT_EQ(w.at(kSpeedError), "0.25");
  EXPECT_EQ(w.at(kIn), "no");
  EXPECT_EQ(summary(table), "followers in range: 1 of 2 (0 joining)");
}

TEST(StatusBoard, SummaryCountsInRangeFollowersOfAllAndJoining) {
  StatusBoard board;
  board.update(status("cat", "leader", 0, 1.0));
  fleet::ConvoyStatus in = follower("bob", 1, "cat", 1.0);
  in.in_range = true;
  board.update(in);
  board.update(follower("abe", 2, "bob", 1.0));  // convoying, out of range
  fleet::ConvoyStatus joining = follower("eve", 3, "abe", 1.0);
  joining.activity = fleet::Activity::kJoining;
  joining.in_range = true;
  board.update(joining);
  board.update(status("ann", "idle", 0, 1.0));  // not a follower
  fleet::ConvoyStatus returning = status("amy", "returning", 0, 1.0);
  returning.activity = fleet::Activity::kReturning;
  board.update(returning);  // left the convoy: not a follower either
  EXPECT_EQ(summary(board.render(1.0)), "followers in range: 1 of 3 (1 joining)");
}

TEST(StatusBoard, HaltedVehicleShowsHalted) {
  StatusBoard board;
  fleet::ConvoyStatus leader = status("cat", "leader", 0, 1.0);
  leader.halted = true;
  board.update(leader);
  fleet::ConvoyStatus held = follower("bob", 1, "cat", 1.0);
  held.halted = true;
  held.range_error_m = 0.5;
  held.in_range = true;
  board.update(held);
  const std::string table = board.render(1.0);
  EXPECT_EQ(words(row(table, "bob")).at(kState), "halted");
  EXPECT_NE(row(table, "cat").find(" halted "), std::string::npos);
  // A halted follower still on its target's trail keeps its range figures.
  EXPECT_EQ(words(row(table, "bob")).at(kRangeError), "0.50");
  EXPECT_EQ(words(row(table, "bob")).at(kIn), "yes");
}

TEST(StateLabel, HaltedElseTheActivitysName) {
  fleet::ConvoyStatus s;
  s.activity = fleet::Activity::kConvoying;
  EXPECT_EQ(state_label(s), "convoying");
  s.activity = fleet::Activity::kJoining;
  EXPECT_EQ(state_label(s), "joining");
  s.activity = fleet::Activity::kLeading;
  EXPECT_EQ(state_label(s), "leading");
  s.activity = fleet::Activity::kIdle;
  EXPECT_EQ(state_label(s), "idle");
  s.activity = fleet::Activity::kReturning;
  EXPECT_EQ(state_label(s), "returning");
  s.activity = fleet::Activity::kHome;
  EXPECT_EQ(state_label(s), "home");
  s.halted = true;
  EXPECT_EQ(state_label(s), "halted");
  s.activity = fleet::Activity::kConvoying;
  EXPECT_EQ(state_label(s), "halted");
}

TEST(StatusBoard, VehicleNotHeardForStaleSecondsIsSilentWithTheTimeSince) {
  StatusBoard board;
  board.update(follower("bob", 1, "cat", 10.0));
  board.update(report("bob", 1.0, 10.0));
  board.update(status("cat", "leader", 0, 20.0));
  const std::string table = board.render(22.0);
  const std::string bob = row(table, "bob");
  EXPECT_EQ(bob.substr(bob.size() - std::string("silent 12 s").size()), "silent 12 s");
  EXPECT_EQ(words(row(table, "cat")).back(), "now");
  // Exactly stale_s is not yet silent; a custom stale_s applies.
  EXPECT_EQ(words(row(board.render(15.0), "bob")).back(), "now");
  EXPECT_NE(row(board.render(15.0, 4.0), "bob").find("silent 5 s"), std::string::npos);
  // Seconds are rounded to whole ones.
  EXPECT_NE(row(board.render(27.6), "bob").find("silent 18 s"), std::string::npos);
}

TEST(StatusBoard, NewerNodeReportKeepsAVehicleHeard) {
  StatusBoard board;
  board.update(follower("bob", 1, "cat", 10.0));
  board.update(report("bob", 1.0, 19.0));
  EXPECT_EQ(words(row(board.render(22.0), "bob")).back(), "now");
}

TEST(StatusBoard, RouteCompleteOnceALeaderSaysSo) {
  StatusBoard board;
  EXPECT_FALSE(board.route_complete());
  fleet::ConvoyStatus leader = status("cat", "leader", 0, 1.0);
  leader.behaviours = "waypoint:complete";  // a name in a string is not the route's state
  board.update(leader);
  board.update(follower("bob", 1, "cat", 1.0));
  EXPECT_FALSE(board.route_complete());
  EXPECT_EQ(summary(board.render(1.0)).find("route complete"), std::string::npos);
  leader.route_complete = true;
  leader.stamp_s = 2.0;
  board.update(leader);
  EXPECT_TRUE(board.route_complete());
  EXPECT_EQ(summary(board.render(2.0)),
            "followers in range: 0 of 1 (0 joining)   (route complete)");
}

}  // namespace
}  // namespace convoy::gs
