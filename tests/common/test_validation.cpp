#include "convoy/common/validation.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

namespace convoy {
namespace {

std::string message_of(void (*f)()) {
  try {
    f();
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "no throw";
}

TEST(Validation, MessagesNameKeyValueAndRule) {
  EXPECT_EQ(message_of([] { require_positive("a.b", -3.0); }), "a.b = -3: must be > 0");
  EXPECT_EQ(message_of([] { require_positive("a.b", 0.0); }), "a.b = 0: must be > 0");
  EXPECT_EQ(message_of([] { require_finite("k", NAN); }), "k = nan: must be a finite number");
  EXPECT_EQ(message_of([] { require_non_negative("k", -INFINITY); }),
            "k = -inf: must be a finite number");
  EXPECT_EQ(message_of([] { require_non_negative("k", -0.5); }), "k = -0.5: must be >= 0");
  EXPECT_EQ(message_of([] { require_in_range("k", 7.0, 0.0, 5.0); }), "k = 7: must be in [0, 5]");
}

TEST(Validation, GoodValuesPass) {
  EXPECT_NO_THROW(require_positive("k", 1e-9));
  EXPECT_NO_THROW(require_non_negative("k", 0.0));
  EXPECT_NO_THROW(require_in_range("k", 5.0, 0.0, 5.0));
}

TEST(FormatValue, ShortestRoundTrip) {
  EXPECT_EQ(format_value(0.1), "0.1");
  EXPECT_EQ(format_value(1e300), "1e+300");
  EXPECT_EQ(format_value(INFINITY), "inf");
}

}  // namespace
}  // namespace convoy
