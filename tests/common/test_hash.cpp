#include "convoy/common/hash.h"

#include <gtest/gtest.h>

namespace convoy {
namespace {

TEST(Fnv1a, MatchesThePublishedTestVectors) {
  EXPECT_EQ(fnv1a_64(""), 0xcbf29ce484222325ULL);
  EXPECT_EQ(fnv1a_64("a"), 0xaf63dc4c8601ec8cULL);
  EXPECT_EQ(fnv1a_64("foobar"), 0x85944171f73967e8ULL);
}

TEST(Fnv1a, ChainedPartsHashLikeTheirConcatenation) {
  EXPECT_EQ(fnv1a_64("bar", fnv1a_64("foo")), fnv1a_64("foobar"));
  EXPECT_NE(fnv1a_64("abe"), fnv1a_64("ben"));
}

}  // namespace
}  // namespace convoy
