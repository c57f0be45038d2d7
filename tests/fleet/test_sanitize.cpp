// Sanitising of received fleet samples: names, non-finite values and ranges, by reason.
#include "convoy/fleet/sanitize.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

namespace convoy::fleet {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

TEST(Sanitize, NamesMustBeShortAndPlain) {
  EXPECT_TRUE(valid_vehicle_name("abe"));
  EXPECT_TRUE(valid_vehicle_name("v-07_b"));
  EXPECT_FALSE(valid_vehicle_name(""));
  EXPECT_FALSE(valid_vehicle_name("a b"));
  EXPECT_FALSE(valid_vehicle_name("a\nb"));
  EXPECT_FALSE(valid_vehicle_name(std::string(65, 'a')));
}

TEST(Sanitize, BadSamplesAreDroppedAndCountedByReason) {
  RejectCounters c;
  NodeReport good{"abe", 1.0, 2.0, 90.0, 1.2, 3.0, Role::kLeader};
  EXPECT_TRUE(sanitize(good, c));
  NodeReport nan_pos = good;
  nan_pos.x_m = kNaN;
  EXPECT_FALSE(sanitize(nan_pos, c));
  NodeReport far = good;
  far.y_m = 1e9;
  EXPECT_FALSE(sanitize(far, c));
  NodeReport fast = good;
  fast.speed_mps = 300.0;
  EXPECT_FALSE(sanitize(fast, c));
  NodeReport bad_name = good;
  bad_name.vehicle = "a;b";
  EXPECT_FALSE(sanitize(bad_name, c));
  EXPECT_EQ(c.non_finite, 1u);
  EXPECT_EQ(c.out_of_range, 2u);
  EXPECT_EQ(c.bad_name, 1u);

  TrajectoryPoint p;
  p.sender = "abe";
  p.recipient = "ben";
  EXPECT_TRUE(sanitize(p, c));
  p.turn_rate_degps = kInf;
  EXPECT_FALSE(sanitize(p, c));
  p.turn_rate_degps = 1000.0;
  EXPECT_FALSE(sanitize(p, c));

  NeighbourError e{"ben", 0, 1.0, 0.1, 2.0};  // rank 0 is the leader: no errors
  EXPECT_FALSE(sanitize(e, c));
  e.rank = 2;
  EXPECT_TRUE(sanitize(e, c));

  Task t;
  t.issuer = "gs";
  EXPECT_FALSE(sanitize(t, c));  // a waypoint task without points
  t.points = {{0.0, 0.0}, {kNaN, 1.0}};
  EXPECT_FALSE(sanitize(t, c));
  t.points = {{0.0, 0.0}, {10.0, 1.0}};
  EXPECT_TRUE(sanitize(t, c));
  t.laps = 0;
  EXPECT_FALSE(sanitize(t, c));

  Bid b{1, "abe", -5.0, 0.0};
  EXPECT_FALSE(sanitize(b, c));
  b.cost_m = 12.0;
  EXPECT_TRUE(sanitize(b, c));

  ConvoyStatus s;  // what the ground station shows and logs
  s.vehicle = "abe";
  s.role = Role::kFollower;
  s.target = "cal";
  EXPECT_TRUE(sanitize(s, c));
  s.range_error_m = kNaN;
  EXPECT_FALSE(sanitize(s, c));
  s.range_error_m = 1.0;
  s.rank = -1;
  EXPECT_FALSE(sanitize(s, c));
  s.rank = 1;
  s.target = "x y";
  EXPECT_FALSE(sanitize(s, c));
  s.target = "cal";
  s.peers_heard = -3;
  EXPECT_FALSE(sanitize(s, c));
}

}  // namespace
}  // namespace convoy::fleet
