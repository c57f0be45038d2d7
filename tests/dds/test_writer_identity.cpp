// Who may write which fleet sample under DDS-Security (writer_identity.h), without middleware.

#include "convoy/dds/writer_identity.h"

#include <gtest/gtest.h>

namespace convoy::dds {
namespace {

TEST(WriterIdentity, ReadsNameAndRoleFromTheCertificateSubject) {
  const auto id = identity_from_subject("/O=convoy/OU=vehicle/CN=abe");
  ASSERT_TRUE(id.has_value());
  EXPECT_EQ(id->name, "abe");
  EXPECT_EQ(id->role, "vehicle");
  const auto gs = identity_from_subject("/CN=ground_station/OU=ground_station/O=convoy");
  ASSERT_TRUE(gs.has_value());
  EXPECT_EQ(gs->role, "ground_station");
}

TEST(WriterIdentity, RefusesSubjectsWithoutAValidNameOrRole) {
  EXPECT_FALSE(identity_from_subject(""));
  EXPECT_FALSE(identity_from_subject("/O=convoy/CN=abe"));               // no role
  EXPECT_FALSE(identity_from_subject("/O=convoy/OU=vehicle"));           // no name
  EXPECT_FALSE(identity_from_subject("/O=convoy/OU=admiral/CN=abe"));    // unknown role
  EXPECT_FALSE(identity_from_subject("/O=convoy/OU=vehicle/CN=a b;c"));  // not a vehicle name
  EXPECT_FALSE(identity_from_subject("O=convoy/OU=vehicle/CN=abe"));     // not one-line form
  EXPECT_FALSE(identity_from_subject("/O=convoy/OU=vehicle/CNabe"));
}

const WriterIdentity kAbe{"abe", "vehicle"};
const WriterIdentity kGround{"ground_station", "ground_station"};
const WriterIdentity kObserver{"observer", "observer"};

TEST(WriterIdentity, AVehicleWritesOnlyUnderItsOwnName) {
  EXPECT_TRUE(may_write(kAbe, fleet::TrajectoryPoint{"abe", "ben", 1, 1, 0, 0, 0, 1.2, 0, 0}));
  EXPECT_FALSE(may_write(kAbe, fleet::TrajectoryPoint{"ben", "cal", 1, 1, 0, 0, 0, 1.2, 0, 0}));
  fleet::NodeReport report;
  report.vehicle = "abe";
  EXPECT_TRUE(may_write(kAbe, report));
  report.vehicle = "ben";
  EXPECT_FALSE(may_write(kAbe, report));
  fleet::NeighbourError error;
  error.vehicle = "ben";
  EXPECT_FALSE(may_write(kAbe, error));
  fleet::ConvoyStatus status;
  status.vehicle = "ben";
  EXPECT_FALSE(may_write(kAbe, status));
  EXPECT_TRUE(may_write(kAbe, fleet::Bid{7, "abe", 3.0, 1.0}));
  EXPECT_FALSE(may_write(kAbe, fleet::Bid{7, "ben", 3.0, 1.0}));
}

TEST(WriterIdentity, OnlyAGroundStationPostsARouteOrACommand) {
  fleet::Task route;
  route.kind = fleet::TaskKind::kWaypoint;
  route.issuer = "abe";
  EXPECT_FALSE(may_write(kAbe, route));
  EXPECT_TRUE(may_write(kGround, route));
  fleet::Task convoy;
  convoy.kind = fleet::TaskKind::kConvoy;
  convoy.issuer = "abe";
  EXPECT_TRUE(may_write(kAbe, convoy));
  convoy.issuer = "ben";
  EXPECT_FALSE(may_write(kAbe, convoy));
  EXPECT_FALSE(may_write(kGround, convoy));  // convoy auctions are the vehicles'
  const fleet::GroundCommand halt{};
  EXPECT_TRUE(may_write(kGround, halt));
  EXPECT_FALSE(may_write(kAbe, halt));
}

TEST(WriterIdentity, AnObserverWritesNothing) {
  fleet::NodeReport report;
  report.vehicle = "observer";
  EXPECT_FALSE(may_write(kObserver, report));
  EXPECT_FALSE(may_write(kObserver, fleet::GroundCommand{}));
}

}  // namespace
}  // namespace convoy::dds
