#include "convoy/network/token_bucket.h"

#include <gtest/gtest.h>

namespace convoy::network {
namespace {

TEST(TokenBucket, ABurstPassesAtOnceThenPacketsWaitForTokens) {
  TokenBucket b(1000.0, 3000.0, 10.0);  // 1000 B/s, 3000 B burst
  EXPECT_DOUBLE_EQ(*b.admit(0.0, 1500.0), 0.0);
  EXPECT_DOUBLE_EQ(*b.admit(0.0, 1500.0), 0.0);
  EXPECT_DOUBLE_EQ(*b.admit(0.0, 500.0), 0.5);     // 500 B at 1000 B/s
  EXPECT_DOUBLE_EQ(*b.admit(0.0, 1000.0), 1.5);    // behind the one before
  EXPECT_DOUBLE_EQ(*b.admit(10.0, 3000.0), 10.0);  // refilled, capped at the burst
  EXPECT_DOUBLE_EQ(*b.admit(10.0, 100.0), 10.1);
}

TEST(TokenBucket, DropsWhatWouldWaitLongerThanTheQueueAndTakesNoTokens) {
  TokenBucket b(1000.0, 1000.0, 0.5);
  EXPECT_TRUE(b.admit(0.0, 1000.0));
  EXPECT_DOUBLE_EQ(*b.admit(0.0, 500.0), 0.5);
  EXPECT_FALSE(b.admit(0.0, 1.0));  // would leave at 0.501
  EXPECT_DOUBLE_EQ(*b.admit(0.5, 500.0), 1.0);
}

TEST(TokenBucket, ThroughputUnderOverloadIsTheRateWithinOnePercent) {
  // 64 kbit/s offered 2x: 1000 B every 62.5 ms for 100 s.
  const double rate = 64e3 / 8.0;
  TokenBucket b(rate, 3000.0, 0.5);
  double delivered = 0.0;
  double last_s = 0.0;
  for (int i = 0; i < 1600; ++i) {
    const auto t = b.admit(i * 0.0625, 1000.0);
    if (t) {
      delivered += 1000.0;
      last_s = *t;
    }
  }
  EXPECT_NEAR(delivered / last_s, rate, 0.01 * rate);
}

TEST(TokenBucket, TimeNeverGoesBack) {
  TokenBucket b(1000.0, 1000.0, 5.0);
  EXPECT_TRUE(b.admit(5.0, 1000.0));
  EXPECT_DOUBLE_EQ(*b.admit(1.0, 1000.0), 6.0);  // taken as 5.0
}

}  // namespace
}  // namespace convoy::network
