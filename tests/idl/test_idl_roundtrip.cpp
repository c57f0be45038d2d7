// The fastddsgen path: a generated type serialises to CDR and back unchanged, and its key is
// the sender.
#include <gtest/gtest.h>

#include <fastdds/rtps/common/SerializedPayload.h>

#include "convoy_typesPubSubTypes.h"

namespace {

TEST(IdlRoundTrip, TrajectoryPointSurvivesCdr) {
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

  convoy_idl::TrajectoryPointPubSubType type;
  eprosima::fastrtps::rtps::SerializedPayload_t payload(type.m_typeSize);
  ASSERT_TRUE(type.serialize(&p, &payload));
  convoy_idl::TrajectoryPoint back;
  ASSERT_TRUE(type.deserialize(&payload, &back));
  EXPECT_EQ(back, p);
  EXPECT_EQ(back.sender(), "abe");
  EXPECT_EQ(back.seq(), 123456789012ULL);
  EXPECT_DOUBLE_EQ(back.turn_rate_degps(), -3.5);
  EXPECT_EQ(std::string(type.getName()), "convoy_idl::TrajectoryPoint");

  // Keyed by sender: same sender, same instance handle; another sender, another handle.
  eprosima::fastrtps::rtps::InstanceHandle_t h1, h2, h3;
  ASSERT_TRUE(type.getKey(&p, &h1));
  back.seq(7);
  ASSERT_TRUE(type.getKey(&back, &h2));
  back.sender("cal");
  ASSERT_TRUE(type.getKey(&back, &h3));
  EXPECT_EQ(h1, h2);
  EXPECT_NE(h1, h3);
}

}  // namespace
