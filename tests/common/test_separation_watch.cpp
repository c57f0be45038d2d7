#include "convoy/common/separation_watch.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>

namespace convoy {
namespace {

TEST(SeparationWatch, KeepsTheClosestPairAndOneEventPerEntryIntoCollision) {
  SeparationWatch w({"abe", "ben", "cal"}, 1.0);
  EXPECT_TRUE(std::isinf(w.summary().min_separation_m));
  w.add(0.0, {{0.0, 0.0}, {5.0, 0.0}, {0.0, 9.0}});
  w.add(1.0, {{0.0, 0.0}, {0.8, 0.0}, {0.0, 9.0}});  // abe and ben touch
  w.add(2.0, {{0.0, 0.0}, {0.5, 0.0}, {0.0, 9.0}});  // still: the same event, closer
  w.add(3.0, {{0.0, 0.0}, {3.0, 0.0}, {0.0, 9.0}});
  w.add(4.0, {{0.0, 0.0}, {0.9, 0.0}, {0.0, 9.0}});  // a second entry
  const SeparationSummary& s = w.summary();
  EXPECT_DOUBLE_EQ(s.min_separation_m, 0.5);
  EXPECT_DOUBLE_EQ(s.min_separation_t_s, 2.0);
  EXPECT_EQ(s.closest_a, "abe");
  EXPECT_EQ(s.closest_b, "ben");
  ASSERT_EQ(s.collisions, 2);
  EXPECT_DOUBLE_EQ(s.collision_events[0].start_s, 1.0);
  EXPECT_DOUBLE_EQ(s.collision_events[0].end_s, 2.0);
  EXPECT_DOUBLE_EQ(s.collision_events[0].min_separation_m, 0.5);
  EXPECT_DOUBLE_EQ(s.collision_events[1].start_s, 4.0);
}

TEST(SeparationWatch, ANonFinitePositionTakesPartInNoPairAndBadInputThrows) {
  SeparationWatch w({"abe", "ben"}, 1.0);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  w.add(0.0, {{0.0, 0.0}, {nan, 0.0}});
  EXPECT_TRUE(std::isinf(w.summary().min_separation_m));
  EXPECT_EQ(w.summary().collisions, 0);
  EXPECT_THROW(w.add(1.0, {{0.0, 0.0}}), std::invalid_argument);
  EXPECT_THROW(SeparationWatch({"abe"}, -1.0), std::invalid_argument);
  EXPECT_THROW(SeparationWatch({"abe"}, nan), std::invalid_argument);
}

}  // namespace
}  // namespace convoy
