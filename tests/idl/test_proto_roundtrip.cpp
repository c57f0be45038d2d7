// The protoc path: a generated message survives binary and length-delimited round trips.
#include <gtest/gtest.h>

#include <google/protobuf/io/zero_copy_stream_impl.h>
#include <google/protobuf/util/delimited_message_util.h>
#include <google/protobuf/util/message_differencer.h>

#include <sstream>

#include "convoy_log.pb.h"

namespace {

convoy::log::NavSample make(const char* vehicle, double t) {
  convoy::log::NavSample s;
  s.set_vehicle(vehicle);
  s.set_time_s(t);
  s.set_x_m(35.56);
  s.set_y_m(-2.67);
  s.set_heading_deg(46.0);
  s.set_speed_mps(1.2);
  return s;
}

TEST(ProtoRoundTrip, BinarySerialisation) {
  const convoy::log::NavSample s = make("abe", 12.5);
  const std::string bytes = s.SerializeAsString();
  convoy::log::NavSample back;
  ASSERT_TRUE(back.ParseFromString(bytes));
  EXPECT_TRUE(google::protobuf::util::MessageDifferencer::Equals(s, back));
  EXPECT_EQ(back.vehicle(), "abe");
  EXPECT_DOUBLE_EQ(back.heading_deg(), 46.0);
}

TEST(ProtoRoundTrip, LengthDelimitedLog) {
  std::stringstream log;
  for (int i = 0; i < 3; ++i) {
    ASSERT_TRUE(google::protobuf::util::SerializeDelimitedToOstream(make("ben", i), &log));
  }
  google::protobuf::io::IstreamInputStream in(&log);
  convoy::log::NavSample back;
  bool clean_eof = false;
  for (int i = 0; i < 3; ++i) {
    ASSERT_TRUE(google::protobuf::util::ParseDelimitedFromZeroCopyStream(&back, &in, &clean_eof));
    EXPECT_DOUBLE_EQ(back.time_s(), i);
  }
  EXPECT_FALSE(google::protobuf::util::ParseDelimitedFromZeroCopyStream(&back, &in, &clean_eof));
  EXPECT_TRUE(clean_eof);
}

}  // namespace
