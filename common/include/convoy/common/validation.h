#pragma once
// Helpers for the one validate() of each config struct. Every failure throws ConfigError with
// a message naming the key, the offending value and the rule, e.g.
//   "hull.mass_surge_kg = -3: must be > 0".

#include <stdexcept>
#include <string>
#include <string_view>

namespace convoy {

/// Thrown when a configuration value is invalid; what() names the key and the value.
class ConfigError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

/// Formats a double the way error messages show it (shortest round-trip form, "nan", "inf").
std::string format_value(double value);

/// Formats a string the way error messages show it: quoted, with non-printable bytes, quotes
/// and backslashes escaped as \xNN so that a message always stays on one line.
std::string quote_value(std::string_view text);

/// Throws ConfigError("<key> = <value>: <rule>").
[[noreturn]] void fail_config(std::string_view key, double value, std::string_view rule);

/// value must be finite.
void require_finite(std::string_view key, double value);
/// value must be finite and > 0.
void require_positive(std::string_view key, double value);
/// value must be finite and >= 0.
void require_non_negative(std::string_view key, double value);
/// value must be finite and in [lo, hi].
void require_in_range(std::string_view key, double value, double lo, double hi);

}  // namespace convoy
