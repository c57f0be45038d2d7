#include "convoy/common/validation.h"

#include <charconv>
#include <cmath>
#include <cstdio>

namespace convoy {

std::string format_value(double value) {
  if (std::isnan(value)) return "nan";
  if (std::isinf(value)) return value > 0 ? "inf" : "-inf";
  char buf[64];
  const auto res = std::to_chars(buf, buf + sizeof buf, value);
  return std::string(buf, res.ptr);
}

std::string quote_value(std::string_view text) {
  std::string out = "\"";
  for (const char c : text) {
    const auto byte = static_cast<unsigned char>(c);
    if (byte < 0x20 || byte >= 0x7f || c == '"' || c == '\\') {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\x%02x", static_cast<unsigned>(byte));
      out += buf;
    } else {
      out += c;
    }
  }
  return out + "\"";
}

void fail_config(std::string_view key, double value, std::string_view rule) {
  std::string msg(key);
  msg += " = ";
  msg += format_value(value);
  msg += ": ";
  msg += rule;
  throw ConfigError(msg);
}

void require_finite(std::string_view key, double value) {
  if (!std::isfinite(value)) fail_config(key, value, "must be a finite number");
}

void require_positive(std::string_view key, double value) {
  require_finite(key, value);
  if (!(value > 0.0)) fail_config(key, value, "must be > 0");
}

void require_non_negative(std::string_view key, double value) {
  require_finite(key, value);
  if (value < 0.0) fail_config(key, value, "must be >= 0");
}

void require_in_range(std::string_view key, double value, double lo, double hi) {
  require_finite(key, value);
  if (value < lo || value > hi) {
    fail_config(key, value, "must be in [" + format_value(lo) + ", " + format_value(hi) + "]");
  }
}

}  // namespace convoy
