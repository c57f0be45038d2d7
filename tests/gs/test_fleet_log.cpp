// The fleet log (fleet_log.h): every message kind to a record and back; log files and faults.
#include "convoy/gs/fleet_log.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <limits>
#include <stdexcept>
#include <string>
#include <system_error>
#include <variant>
#include <vector>

#include <google/protobuf/util/delimited_message_util.h>

namespace convoy::gs {
namespace {

namespace fs = std::filesystem;

// The message in to_record(message, 12.5) read back by from_record, as a T.
template <typename T>
T round_trip(const fleet::FleetMessage& message) {
  const convoy::log::FleetRecord record = to_record(message, 12.5);
  EXPECT_DOUBLE_EQ(record.received_sim_s(), 12.5);
  fleet::FleetMessage out;
  EXPECT_TRUE(from_record(record, out));
  EXPECT_TRUE(std::holds_alternative<T>(out)) << "read back as " << fleet::kind_name(out);
  return std::holds_alternative<T>(out) ? std::get<T>(out) : T{};
}

fleet::Task convoy_task() {
  fleet::Task t;
  t.task_id = 7;
  t.kind = fleet::TaskKind::kConvoy;
  t.issuer = "cat";
  t.posted_s = 31.5;
  t.points = {{1.5, -2.25}, {30.0, 40.0}, {-7.0, 8.125}};
  t.laps = 3;
  t.speed_mps = 1.4;
  t.target = "bob";
  t.chain = {"cat", "bob"};
  return t;
}

fleet::ConvoyStatus busy_status() {
  fleet::ConvoyStatus s;
  s.vehicle = "bob";
  s.role = fleet::Role::kFollower;
  s.target = "cat";
  s.rank = 2;
  s.queue_length = 17;
  s.range_error_m = -1.25;
  s.speed_error_mps = 0.125;
  s.desired_speed_mps = 1.3;
  s.desired_heading_deg = 271.5;
  s.in_range = true;
  s.behaviours = "convoy:running,collision:idle";
  s.stamp_s = 44.5;
  s.peers_heard = 4;
  s.activity = fleet::Activity::kReturning;
  s.halted = true;
  s.last_command_id = 0xDEADBEEFu;
  s.route_complete = true;
  return s;
}

fleet::NodeReport node_report(const std::string& vehicle, double stamp_s) {
  fleet::NodeReport n;
  n.vehicle = vehicle;
  n.x_m = 3.5;
  n.y_m = -4.0;
  n.heading_deg = 45.0;
  n.speed_mps = 1.1;
  n.stamp_s = stamp_s;
  n.role = fleet::Role::kFollower;
  return n;
}

convoy::log::LogHeader header() {
  convoy::log::LogHeader h;
  h.set_mission("missions/stress_circuit.pbtxt");
  set_header_policy(h, behaviours::Policy::kPdPsc);
  h.set_ideal_range_m(7.5);
  h.set_vehicles(5);
  h.set_seed(20260915u);
  h.set_warp(4.0);
  return h;
}

// A directory of its own for each test, removed with everything in it afterwards.
class ScratchDir {
 public:
  ScratchDir()
      : path_(fs::temp_directory_path() /
              ("convoy_test_fleet_log_" + std::to_string(::getpid()) + "_" +
               ::testing::UnitTest::GetInstance()->current_test_info()->name())) {
    fs::remove_all(path_);
    fs::create_directories(path_);
  }
  ~ScratchDir() {
    std::error_code ignored;
    fs::remove_all(path_, ignored);
  }
  ScratchDir(const ScratchDir&) = delete;
  ScratchDir& operator=(const ScratchDir&) = delete;
  std::string file(const std::string& name) const { return (path_ / name).string(); }

 private:
  fs::path path_;
};

void write_bytes(const std::string& path, const std::string& bytes) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out << bytes;
}

// The message of std::runtime_error thrown by read_log(path), or "" when none is thrown.
std::string read_log_error(const std::string& path) {
  try {
    read_log(path);
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "";
}

TEST(FleetRecord, TrajectoryPointRoundTrips) {
  fleet::TrajectoryPoint p;
  p.sender = "cat";
  p.recipient = "bob";
  p.convoy_id = 3;
  p.seq = 123456789012ull;
  p.x_m = -12.5;
  p.y_m = 99.75;
  p.seed_time_s = 61.25;
  p.speed_mps = 1.2;
  p.heading_deg = 359.5;
  p.turn_rate_degps = -4.5;
  const fleet::FleetMessage m = p;
  EXPECT_EQ(to_record(m, 0.0).sample_case(), convoy::log::FleetRecord::kTrajectoryPoint);
  const auto q = round_trip<fleet::TrajectoryPoint>(m);
  EXPECT_EQ(q.sender, "cat");
  EXPECT_EQ(q.recipient, "bob");
  EXPECT_EQ(q.convoy_id, 3u);
  EXPECT_EQ(q.seq, 123456789012ull);
  EXPECT_DOUBLE_EQ(q.x_m, -12.5);
  EXPECT_DOUBLE_EQ(q.y_m, 99.75);
  EXPECT_DOUBLE_EQ(q.seed_time_s, 61.25);
  EXPECT_DOUBLE_EQ(q.speed_mps, 1.2);
  EXPECT_DOUBLE_EQ(q.heading_deg, 359.5);
  EXPECT_DOUBLE_EQ(q.turn_rate_degps, -4.5);
}

TEST(FleetRecord, NeighbourErrorRoundTrips) {
  fleet::NeighbourError e;
  e.vehicle = "abe";
  e.rank = 3;
  e.range_error_m = -2.75;
  e.speed_error_mps = 0.3;
  e.stamp_s = 88.5;
  const fleet::FleetMessage m = e;
  EXPECT_EQ(to_record(m, 0.0).sample_case(), convoy::log::FleetRecord::kNeighbourError);
  const auto f = round_trip<fleet::NeighbourError>(m);
  EXPECT_EQ(f.vehicle, "abe");
  EXPECT_EQ(f.rank, 3);
  EXPECT_DOUBLE_EQ(f.range_error_m, -2.75);
  EXPECT_DOUBLE_EQ(f.speed_error_mps, 0.3);
  EXPECT_DOUBLE_EQ(f.stamp_s, 88.5);
}

TEST(FleetRecord, NodeReportRoundTrips) {
  const fleet::FleetMessage m = node_report("bob", 17.5);
  EXPECT_EQ(to_record(m, 0.0).sample_case(), convoy::log::FleetRecord::kNodeReport);
  const auto n = round_trip<fleet::NodeReport>(m);
  EXPECT_EQ(n.vehicle, "bob");
  EXPECT_DOUBLE_EQ(n.x_m, 3.5);
  EXPECT_DOUBLE_EQ(n.y_m, -4.0);
  EXPECT_DOUBLE_EQ(n.heading_deg, 45.0);
  EXPECT_DOUBLE_EQ(n.speed_mps, 1.1);
  EXPECT_DOUBLE_EQ(n.stamp_s, 17.5);
  EXPECT_EQ(n.role, fleet::Role::kFollower);
}

TEST(FleetRecord, ConvoyTaskRoundTripsWithPointsAndChain) {
  const fleet::FleetMessage m = convoy_task();
  EXPECT_EQ(to_record(m, 0.0).sample_case(), convoy::log::FleetRecord::kTask);
  const auto t = round_trip<fleet::Task>(m);
  EXPECT_EQ(t.task_id, 7u);
  EXPECT_EQ(t.kind, fleet::TaskKind::kConvoy);
  EXPECT_EQ(t.issuer, "cat");
  EXPECT_DOUBLE_EQ(t.posted_s, 31.5);
  ASSERT_EQ(t.points.size(), 3u);
  EXPECT_DOUBLE_EQ(t.points[0].x_m, 1.5);
  EXPECT_DOUBLE_EQ(t.points[0].y_m, -2.25);
  EXPECT_DOUBLE_EQ(t.points[1].x_m, 30.0);
  EXPECT_DOUBLE_EQ(t.points[1].y_m, 40.0);
  EXPECT_DOUBLE_EQ(t.points[2].x_m, -7.0);
  EXPECT_DOUBLE_EQ(t.points[2].y_m, 8.125);
  EXPECT_EQ(t.laps, 3);
  EXPECT_DOUBLE_EQ(t.speed_mps, 1.4);
  EXPECT_EQ(t.target, "bob");
  EXPECT_EQ(t.chain, (std::vector<std::string>{"cat", "bob"}));
}

TEST(FleetRecord, WaypointTaskRoundTripsAsWaypoint) {
  fleet::Task w = convoy_task();
  w.kind = fleet::TaskKind::kWaypoint;
  w.target.clear();
  w.chain.clear();
  const auto t = round_trip<fleet::Task>(w);
  EXPECT_EQ(t.kind, fleet::TaskKind::kWaypoint);
  EXPECT_EQ(t.points.size(), 3u);
  EXPECT_TRUE(t.target.empty());
  EXPECT_TRUE(t.chain.empty());
}

// The target's position a convoy task was posted with (the bidders' Dubins goal).
TEST(FleetRecord, ConvoyTaskKeepsItsTargetPosition) {
  fleet::Task task = convoy_task();
  task.target_x_m = 25.5;
  task.target_y_m = -13.0;
  const auto t = round_trip<fleet::Task>(task);
  EXPECT_DOUBLE_EQ(t.target_x_m, 25.5);
  EXPECT_DOUBLE_EQ(t.target_y_m, -13.0);
}

TEST(FleetRecord, BidRoundTrips) {
  fleet::Bid b;
  b.task_id = 9;
  b.bidder = "dan";
  b.cost_m = 41.25;
  b.stamp_s = 12.0;
  const fleet::FleetMessage m = b;
  EXPECT_EQ(to_record(m, 0.0).sample_case(), convoy::log::FleetRecord::kBid);
  const auto c = round_trip<fleet::Bid>(m);
  EXPECT_EQ(c.task_id, 9u);
  EXPECT_EQ(c.bidder, "dan");
  EXPECT_DOUBLE_EQ(c.cost_m, 41.25);
  EXPECT_DOUBLE_EQ(c.stamp_s, 12.0);
}

TEST(FleetRecord, ConvoyStatusRoundTripsWithActivityHaltAndCommandId) {
  const fleet::FleetMessage m = busy_status();
  EXPECT_EQ(to_record(m, 0.0).sample_case(), convoy::log::FleetRecord::kStatus);
  EXPECT_EQ(to_record(m, 0.0).status().activity(), convoy::log::ACTIVITY_RETURNING);
  EXPECT_EQ(to_record(m, 0.0).status().role(), convoy::log::ROLE_FOLLOWER);
  EXPECT_TRUE(to_record(m, 0.0).status().legacy_role().empty());  // typed only
  const auto s = round_trip<fleet::ConvoyStatus>(m);
  EXPECT_EQ(s.vehicle, "bob");
  EXPECT_EQ(s.role, fleet::Role::kFollower);
  EXPECT_EQ(s.target, "cat");
  EXPECT_EQ(s.rank, 2);
  EXPECT_EQ(s.queue_length, 17);
  EXPECT_DOUBLE_EQ(s.range_error_m, -1.25);
  EXPECT_DOUBLE_EQ(s.speed_error_mps, 0.125);
  EXPECT_DOUBLE_EQ(s.desired_speed_mps, 1.3);
  EXPECT_DOUBLE_EQ(s.desired_heading_deg, 271.5);
  EXPECT_TRUE(s.in_range);
  EXPECT_EQ(s.behaviours, "convoy:running,collision:idle");
  EXPECT_DOUBLE_EQ(s.stamp_s, 44.5);
  EXPECT_EQ(s.peers_heard, 4);
  EXPECT_EQ(s.activity, fleet::Activity::kReturning);
  EXPECT_TRUE(s.halted);
  EXPECT_EQ(s.last_command_id, 0xDEADBEEFu);
  EXPECT_TRUE(s.route_complete);
}

TEST(FleetRecord, EveryActivityRoundTrips) {
  for (fleet::Activity a :
       {fleet::Activity::kIdle, fleet::Activity::kLeading, fleet::Activity::kJoining,
        fleet::Activity::kConvoying, fleet::Activity::kReturning, fleet::Activity::kHome}) {
    fleet::ConvoyStatus s = busy_status();
    s.activity = a;
    s.halted = false;
    const auto back = round_trip<fleet::ConvoyStatus>(s);
    EXPECT_EQ(back.activity, a) << fleet::to_string(a);
    EXPECT_FALSE(back.halted);
  }
}

TEST(FleetRecord, StatusWithoutActivityReadsAsIdle) {
  convoy::log::FleetRecord r = to_record(busy_status(), 1.0);
  r.mutable_status()->clear_activity();  // a log written before activities were recorded
  fleet::FleetMessage out;
  ASSERT_TRUE(from_record(r, out));
  EXPECT_EQ(std::get<fleet::ConvoyStatus>(out).activity, fleet::Activity::kIdle);
  EXPECT_EQ(std::get<fleet::ConvoyStatus>(out).vehicle, "bob");
}

TEST(FleetRecord, GroundCommandRoundTripsWithIdAndVehicle) {
  for (fleet::GroundCommandKind k :
       {fleet::GroundCommandKind::kHalt, fleet::GroundCommandKind::kResume,
        fleet::GroundCommandKind::kReturn}) {
    fleet::GroundCommand g;
    g.kind = k;
    g.stamp_s = 70.5;
    g.command_id = 42;
    g.vehicle = "eve";
    const fleet::FleetMessage m = g;
    EXPECT_EQ(to_record(m, 0.0).sample_case(), convoy::log::FleetRecord::kGroundCommand);
    EXPECT_EQ(to_record(m, 0.0).ground_command().kind(), static_cast<int>(k) + 1);
    const auto c = round_trip<fleet::GroundCommand>(m);
    EXPECT_EQ(c.kind, k) << fleet::to_string(k);
    EXPECT_DOUBLE_EQ(c.stamp_s, 70.5);
    EXPECT_EQ(c.command_id, 42u);
    EXPECT_EQ(c.vehicle, "eve");
  }
  fleet::GroundCommand all;
  all.kind = fleet::GroundCommandKind::kHalt;
  all.command_id = 43;
  const auto c = round_trip<fleet::GroundCommand>(all);
  EXPECT_TRUE(c.vehicle.empty());  // every vehicle
  EXPECT_EQ(c.command_id, 43u);
}

TEST(FleetRecord, HeaderAndEmptyRecordsAreNoMessage) {
  convoy::log::FleetRecord r;
  *r.mutable_header() = header();
  fleet::FleetMessage out;
  EXPECT_FALSE(from_record(r, out));
  EXPECT_FALSE(from_record(convoy::log::FleetRecord{}, out));
}

TEST(FleetRecord, GroundCommandOfUnknownKindIsNoMessage) {
  fleet::GroundCommand g;
  g.command_id = 5;
  convoy::log::FleetRecord r = to_record(g, 1.0);
  r.mutable_ground_command()->set_kind(static_cast<convoy::log::CommandKind>(9));
  fleet::FleetMessage out;
  EXPECT_FALSE(from_record(r, out));
  r.mutable_ground_command()->set_kind(convoy::log::COMMAND_UNSPECIFIED);
  EXPECT_FALSE(from_record(r, out));
  r.mutable_ground_command()->set_legacy_kind("self_destruct");  // an older log's text
  EXPECT_FALSE(from_record(r, out));
}

// Logs written before the enumerated values were typed hold them as text: still read.
TEST(FleetRecord, OlderLogsWithTextValuesStillRead) {
  convoy::log::FleetRecord r = to_record(busy_status(), 1.0);
  auto* s = r.mutable_status();
  s->clear_role();
  s->clear_activity();
  s->set_legacy_role("leader");
  s->set_legacy_activity("leading");
  fleet::FleetMessage out;
  ASSERT_TRUE(from_record(r, out));
  EXPECT_EQ(std::get<fleet::ConvoyStatus>(out).role, fleet::Role::kLeader);
  EXPECT_EQ(std::get<fleet::ConvoyStatus>(out).activity, fleet::Activity::kLeading);
  s->set_legacy_role("admiral");
  EXPECT_FALSE(from_record(r, out));

  fleet::GroundCommand g;
  convoy::log::FleetRecord c = to_record(g, 1.0);
  c.mutable_ground_command()->clear_kind();
  c.mutable_ground_command()->set_legacy_kind("resume");
  ASSERT_TRUE(from_record(c, out));
  EXPECT_EQ(std::get<fleet::GroundCommand>(out).kind, fleet::GroundCommandKind::kResume);

  convoy::log::LogHeader h;
  h.set_legacy_policy("baseline");
  EXPECT_EQ(header_policy(h), behaviours::Policy::kBaseline);
  h.set_policy(convoy::log::POLICY_PD);  // the typed value wins
  EXPECT_EQ(header_policy(h), behaviours::Policy::kPd);
  convoy::log::LogHeader bad;
  bad.set_legacy_policy("pid");
  EXPECT_THROW(header_policy(bad), std::runtime_error);
  EXPECT_THROW(header_policy(convoy::log::LogHeader{}), std::runtime_error);
}

TEST(FleetRecord, StatusOfUnknownActivityIsNoMessage) {
  convoy::log::FleetRecord r = to_record(busy_status(), 1.0);
  r.mutable_status()->set_activity(static_cast<convoy::log::Activity>(42));
  fleet::FleetMessage out;
  EXPECT_FALSE(from_record(r, out));
}

TEST(FleetLogFile, WrittenLogReadsBackHeaderAndRecordsInOrder) {
  const ScratchDir dir;
  const std::string path = dir.file("run.log");
  {
    LogWriter writer(path, header());
    EXPECT_EQ(writer.records(), 1u);  // the header is the file's first record
    writer.write(node_report("abe", 1.0), 1.25);
    writer.write(convoy_task(), 2.5);
    writer.write(busy_status(), 3.75);
    EXPECT_EQ(writer.records(), 4u);
    writer.close();
    writer.close();  // closing twice is harmless
  }
  const FleetLog log = read_log(path);
  EXPECT_FALSE(log.truncated);
  EXPECT_EQ(log.header.mission(), "missions/stress_circuit.pbtxt");
  EXPECT_EQ(header_policy(log.header), behaviours::Policy::kPdPsc);
  EXPECT_DOUBLE_EQ(log.header.ideal_range_m(), 7.5);
  EXPECT_EQ(log.header.vehicles(), 5);
  EXPECT_EQ(log.header.seed(), 20260915u);
  EXPECT_DOUBLE_EQ(log.header.warp(), 4.0);
  ASSERT_EQ(log.messages.size(), 3u);
  EXPECT_DOUBLE_EQ(log.messages[0].received_sim_s, 1.25);
  EXPECT_DOUBLE_EQ(log.messages[1].received_sim_s, 2.5);
  EXPECT_DOUBLE_EQ(log.messages[2].received_sim_s, 3.75);
  ASSERT_TRUE(std::holds_alternative<fleet::NodeReport>(log.messages[0].message));
  EXPECT_EQ(std::get<fleet::NodeReport>(log.messages[0].message).vehicle, "abe");
  ASSERT_TRUE(std::holds_alternative<fleet::Task>(log.messages[1].message));
  EXPECT_EQ(std::get<fleet::Task>(log.messages[1].message).chain,
            (std::vector<std::string>{"cat", "bob"}));
  ASSERT_TRUE(std::holds_alternative<fleet::ConvoyStatus>(log.messages[2].message));
  EXPECT_EQ(std::get<fleet::ConvoyStatus>(log.messages[2].message).last_command_id, 0xDEADBEEFu);
}

// A log is a file: what a receiver drops (fleet::sanitize) is dropped again when it is read.
TEST(FleetLogFile, RecordsAReceiverWouldDropAreDroppedAndCounted) {
  const ScratchDir dir;
  const std::string path = dir.file("edited.log");
  {
    LogWriter writer(path, header());
    writer.write(node_report("abe", 1.0), 1.25);
    fleet::NodeReport nan_report = node_report("ben", 2.0);
    nan_report.x_m = std::numeric_limits<double>::quiet_NaN();
    writer.write(nan_report, 2.25);
    writer.write(node_report("bad name;rm", 3.0), 3.25);
    writer.write(node_report("cal", 4.0), std::numeric_limits<double>::infinity());
  }
  const FleetLog log = read_log(path);
  ASSERT_EQ(log.messages.size(), 1u);
  EXPECT_EQ(std::get<fleet::NodeReport>(log.messages[0].message).vehicle, "abe");
  EXPECT_EQ(log.rejected.non_finite, 2u);
  EXPECT_EQ(log.rejected.bad_name, 1u);
}

TEST(FleetLogFile, WriterClosesTheFileWhenDestroyed) {
  const ScratchDir dir;
  const std::string path = dir.file("run.log");
  {
    LogWriter writer(path, header());
    for (int i = 0; i < 300; ++i) writer.write(node_report("abe", i), i);  // past one flush
  }
  const FleetLog log = read_log(path);
  EXPECT_FALSE(log.truncated);
  ASSERT_EQ(log.messages.size(), 300u);
  EXPECT_DOUBLE_EQ(log.messages.back().received_sim_s, 299.0);
  EXPECT_DOUBLE_EQ(std::get<fleet::NodeReport>(log.messages.back().message).stamp_s, 299.0);
}

TEST(FleetLogFile, HeaderOnlyLogHasNoMessages) {
  const ScratchDir dir;
  const std::string path = dir.file("run.log");
  LogWriter(path, header()).close();
  const FleetLog log = read_log(path);
  EXPECT_FALSE(log.truncated);
  EXPECT_TRUE(log.messages.empty());
  EXPECT_EQ(log.header.vehicles(), 5);
}

TEST(FleetLogFile, FileCutInsideTheLastRecordKeepsTheCompleteOnesAndIsTruncated) {
  const ScratchDir dir;
  const std::string path = dir.file("run.log");
  {
    LogWriter writer(path, header());
    writer.write(node_report("abe", 1.0), 1.0);
    writer.write(node_report("bob", 2.0), 2.0);
    writer.write(busy_status(), 3.0);
  }
  fs::resize_file(path, fs::file_size(path) - 5);  // a writer killed mid-record
  const FleetLog log = read_log(path);
  EXPECT_TRUE(log.truncated);
  ASSERT_EQ(log.messages.size(), 2u);
  EXPECT_EQ(std::get<fleet::NodeReport>(log.messages[0].message).vehicle, "abe");
  EXPECT_EQ(std::get<fleet::NodeReport>(log.messages[1].message).vehicle, "bob");
  EXPECT_EQ(header_policy(log.header), behaviours::Policy::kPdPsc);
}

TEST(FleetLogFile, FileCutOneByteIntoTheLastRecordIsTruncated) {
  const ScratchDir dir;
  const std::string path = dir.file("run.log");
  std::uintmax_t complete = 0;
  {
    LogWriter writer(path, header());
    writer.write(node_report("abe", 1.0), 1.0);
    writer.close();
    complete = fs::file_size(path);
  }
  {
    LogWriter writer(path, header());
    writer.write(node_report("abe", 1.0), 1.0);
    writer.write(busy_status(), 2.0);
  }
  fs::resize_file(path, complete + 1);  // one byte of the next record made it
  const FleetLog log = read_log(path);
  EXPECT_TRUE(log.truncated);
  EXPECT_EQ(log.messages.size(), 1u);
}

TEST(FleetLogFile, ARestartedWriterAppendsAfterTheTornLastRecordOfTheOneKilled) {
  const ScratchDir dir;
  const std::string path = dir.file("run.log");
  {
    LogWriter writer(path, header());
    writer.write(node_report("abe", 1.0), 1.0);
    writer.write(node_report("bob", 2.0), 2.0);
  }
  fs::resize_file(path, fs::file_size(path) - 3);  // killed inside bob's record
  {
    LogWriter writer(path, header(), LogMode::kAppend);
    EXPECT_EQ(writer.appended_to(), 2u);  // the header and abe's report
    EXPECT_GT(writer.cut_bytes(), 0u);
    writer.write(busy_status(), 5.0);
  }
  const FleetLog log = read_log(path);
  EXPECT_FALSE(log.truncated);
  ASSERT_EQ(log.messages.size(), 2u);
  EXPECT_EQ(std::get<fleet::NodeReport>(log.messages[0].message).vehicle, "abe");
  EXPECT_EQ(log.messages[1].received_sim_s, 5.0);
  {
    LogWriter writer(path, header(), LogMode::kAppend);  // a whole log: nothing is cut
    EXPECT_EQ(writer.cut_bytes(), 0u);
    EXPECT_EQ(writer.appended_to(), 3u);
  }
  const std::string fresh = dir.file("fresh.log");  // nothing there yet: a new log
  { LogWriter writer(fresh, header(), LogMode::kAppend); }
  EXPECT_EQ(read_log(fresh).records, 1u);
}

TEST(FleetLogFile, AppendingRefusesAFileThatIsNotThisMissionsLogAndLeavesIt) {
  const ScratchDir dir;
  const std::string path = dir.file("run.log");
  { LogWriter(path, header()).write(node_report("abe", 1.0), 1.0); }
  const auto size = fs::file_size(path);
  convoy::log::LogHeader other = header();
  other.set_vehicles(7);
  try {
    LogWriter writer(path, other, LogMode::kAppend);
    ADD_FAILURE() << "appended to another fleet's log";
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()),
              "log: " + path +
                  " is the log of missions/stress_circuit.pbtxt (5 vehicles), not of "
                  "missions/stress_circuit.pbtxt (7): give another --out");
  }
  EXPECT_EQ(fs::file_size(path), size);
  const std::string text = dir.file("notes.txt");
  { std::ofstream(text) << "not a log"; }
  EXPECT_THROW(LogWriter(text, header(), LogMode::kAppend), std::runtime_error);
  EXPECT_EQ(fs::file_size(text), 9u);
}

TEST(FleetLogFile, MissingFileThrowsNamingThePath) {
  const ScratchDir dir;
  const std::string path = dir.file("no_such.log");
  const std::string what = read_log_error(path);
  EXPECT_NE(what.find(path), std::string::npos) << what;
}

TEST(FleetLogFile, FileThatIsNotALogThrowsNamingThePath) {
  const ScratchDir dir;
  const std::string text = dir.file("notes.txt");
  write_bytes(text, "this is not a convoy log\n");
  const std::string what = read_log_error(text);
  EXPECT_NE(what.find(text), std::string::npos) << what;
  EXPECT_NE(what.find("not a convoy_gs log"), std::string::npos) << what;

  const std::string empty = dir.file("empty.log");
  write_bytes(empty, "");
  EXPECT_NE(read_log_error(empty).find(empty), std::string::npos);
}

TEST(FleetLogFile, RecordsWithoutAHeaderFirstThrowNamingThePath) {
  const ScratchDir dir;
  const std::string path = dir.file("headless.log");
  {
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    ASSERT_TRUE(google::protobuf::util::SerializeDelimitedToOstream(
        to_record(node_report("abe", 1.0), 1.0), &out));
  }
  const std::string what = read_log_error(path);
  EXPECT_NE(what.find(path), std::string::npos) << what;
  EXPECT_NE(what.find("no header"), std::string::npos) << what;
}

TEST(FleetLogFile, CorruptRecordThrowsNamingThePathAndTheRecord) {
  const ScratchDir dir;
  const std::string path = dir.file("corrupt.log");
  LogWriter(path, header()).close();
  {
    std::ofstream out(path, std::ios::binary | std::ios::app);
    out << std::string("\x03\xff\xff\xff", 4);  // a 3-byte record that is not protobuf
  }
  const std::string what = read_log_error(path);
  EXPECT_NE(what.find(path), std::string::npos) << what;
  EXPECT_NE(what.find("record 2"), std::string::npos) << what;
}

TEST(FleetLogFile, WriterOnAnUnwritablePathThrowsNamingIt) {
  const ScratchDir dir;
  const std::string path = dir.file("missing_dir/run.log");
  try {
    LogWriter writer(path, header());
    FAIL() << "expected std::runtime_error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
  }
  EXPECT_FALSE(fs::exists(path));
}

}  // namespace
}  // namespace convoy::gs
