// The fastddsgen path: every generated wire type serialises to CDR and back unchanged, is
// registered under its module name, and keyed types key on the vehicle.
#include <gtest/gtest.h>

#include <fastdds/rtps/common/SerializedPayload.h>

#include <string>

#include "convoy_typesPubSubTypes.h"

namespace {

using eprosima::fastrtps::rtps::InstanceHandle_t;
using eprosima::fastrtps::rtps::SerializedPayload_t;

template <typename PubSub, typename T>
T round_trip(const T& in, const std::string& expected_name) {
  PubSub type;
  EXPECT_EQ(std::string(type.getName()), expected_name);
  SerializedPayload_t payload(type.m_typeSize);
  EXPECT_TRUE(type.serialize(const_cast<T*>(&in), &payload));
  T out;
  EXPECT_TRUE(type.deserialize(&payload, &out));
  EXPECT_EQ(out, in);
  return out;
}

template <typename PubSub, typename T>
InstanceHandle_t key_of(const T& sample) {
  PubSub type;
  InstanceHandle_t handle;
  EXPECT_TRUE(type.getKey(const_cast<T*>(&sample), &handle));
  return handle;
}

TEST(IdlRoundTrip, TrajectoryPointSurvivesCdrAndKeysOnTheSender) {
  convoy_idl::TrajectoryPoint p;
  p.sender("abe");
  p.recipient("ben");
  p.convoy_id(3);
  p.seq(123456789012ULL);
  p.x_m(-68.25);
  p.y_m(-136.5);
  p.seed_time_s(421.75);
  p.speed_mps(1.2);
  p.heading_deg(271.0);
  p.turn_rate_degps(-3.5);
  const auto back =
      round_trip<convoy_idl::TrajectoryPointPubSubType>(p, "convoy_idl::TrajectoryPoint");
  EXPECT_EQ(back.seq(), 123456789012ULL);
  EXPECT_DOUBLE_EQ(back.turn_rate_degps(), -3.5);

  convoy_idl::TrajectoryPoint same = p;
  same.seq(7);
  convoy_idl::TrajectoryPoint other = p;
  other.sender("cal");
  using T = convoy_idl::TrajectoryPointPubSubType;
  EXPECT_EQ(key_of<T>(p), key_of<T>(same));
  EXPECT_NE(key_of<T>(p), key_of<T>(other));
}

TEST(IdlRoundTrip, NeighbourErrorNodeReportAndStatus) {
  convoy_idl::NeighbourError e;
  e.vehicle("deb");
  e.rank(2);
  e.range_error_m(-1.25);
  e.speed_error_mps(0.1);
  e.stamp_s(12.5);
  round_trip<convoy_idl::NeighbourErrorPubSubType>(e, "convoy_idl::NeighbourError");

  convoy_idl::NodeReport n;
  n.vehicle("eve");
  n.x_m(40.28);
  n.y_m(-1.9);
  n.heading_deg(196.0);
  n.speed_mps(1.1);
  n.stamp_s(3.0);
  n.role(convoy_idl::ROLE_FOLLOWER);
  round_trip<convoy_idl::NodeReportPubSubType>(n, "convoy_idl::NodeReport");

  convoy_idl::ConvoyStatus s;
  s.vehicle("abe");
  s.role(convoy_idl::ROLE_FOLLOWER);
  s.target("deb");
  s.rank(3);
  s.queue_length(17);
  s.range_error_m(0.5);
  s.in_range(true);
  s.behaviours("waypoint:idle,convoy_pd:running");
  s.peers_heard(4);
  round_trip<convoy_idl::ConvoyStatusPubSubType>(s, "convoy_idl::ConvoyStatus");

  using K = convoy_idl::NodeReportPubSubType;
  convoy_idl::NodeReport later = n;
  later.stamp_s(4.0);
  EXPECT_EQ(key_of<K>(n), key_of<K>(later));
}

TEST(IdlRoundTrip, TaskWithRouteAndChainAndBid) {
  convoy_idl::Task t;
  t.task_id(2);
  t.kind(convoy_idl::TASK_CONVOY);
  t.issuer("cal");
  t.posted_s(3.0);
  convoy_idl::Point2D a, b;
  a.x_m(-68.0);
  a.y_m(-136.0);
  b.x_m(47.0);
  b.y_m(-118.0);
  t.points({a, b});
  t.laps(2);
  t.speed_mps(1.2);
  t.target("cal");
  t.target_x_m(34.1);
  t.target_y_m(-27.3);
  t.chain({"cal"});
  const auto back = round_trip<convoy_idl::TaskPubSubType>(t, "convoy_idl::Task");
  ASSERT_EQ(back.points().size(), 2u);
  EXPECT_DOUBLE_EQ(back.points()[1].x_m(), 47.0);
  EXPECT_EQ(back.chain().front(), "cal");
  EXPECT_EQ(back.kind(), convoy_idl::TASK_CONVOY);

  convoy_idl::Bid bid;
  bid.task_id(2);
  bid.bidder("eve");
  bid.cost_m(31.5);
  bid.stamp_s(3.5);
  round_trip<convoy_idl::BidPubSubType>(bid, "convoy_idl::Bid");
  // Keyed on (task, bidder): a re-sent bid is the same instance, another bidder is not.
  using B = convoy_idl::BidPubSubType;
  convoy_idl::Bid resent = bid;
  resent.stamp_s(4.0);
  convoy_idl::Bid other = bid;
  other.bidder("deb");
  EXPECT_EQ(key_of<B>(bid), key_of<B>(resent));
  EXPECT_NE(key_of<B>(bid), key_of<B>(other));
}

TEST(IdlRoundTrip, VehicleBusClockAndGroundCommand) {
  convoy_idl::NavigationState nav;
  nav.vehicle("ben");
  nav.x_m(46.68);
  nav.y_m(-2.13);
  nav.heading_deg(152.0);
  nav.speed_over_ground_mps(0.4);
  nav.course_over_ground_deg(150.0);
  nav.yaw_rate_degps(1.5);
  nav.stamp_s(0.2);
  round_trip<convoy_idl::NavigationStatePubSubType>(nav, "convoy_idl::NavigationState");

  convoy_idl::ThrusterCommand cmd;
  cmd.vehicle("ben");
  cmd.left_pct(66.0);
  cmd.right_pct(54.0);
  cmd.stamp_s(0.2);
  round_trip<convoy_idl::ThrusterCommandPubSubType>(cmd, "convoy_idl::ThrusterCommand");

  convoy_idl::SimClock clock;
  clock.sim_time_s(12.34);
  clock.warp(10.0);
  clock.step(617);
  round_trip<convoy_idl::SimClockPubSubType>(clock, "convoy_idl::SimClock");

  convoy_idl::GroundCommand g;
  g.kind(convoy_idl::COMMAND_HALT);
  g.issuer("gs");
  g.stamp_s(100.0);
  round_trip<convoy_idl::GroundCommandPubSubType>(g, "convoy_idl::GroundCommand");
}

}  // namespace
