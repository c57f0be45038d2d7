#pragma once
// One list of a parameter struct's fields, with the rule each value must meet. A struct with
// scalar parameters declares it once, beside its members:
//
//   struct Gains {
//     double kp = 0.1;
//     int steps = 2;
//     template <class S, class V> static void fields(S& s, V&& v) {
//       v("kp", s.kp, non_negative());
//       v("steps", s.steps);        // no rule here (a cross-field rule in validate())
//     }
//   };
//
// S is the struct, const or not. The visitor is called as v(name, member) or
// v(name, member, rule), where member is a number, bool, string, an enum with
// to_string()/from_string() (found by ADL), or a struct with fields() of its own (nested:
// its keys are "name.<field>"). Generic code then checks every rule (check_fields, the first
// part of each validate()), reads a mission file's values into the structs by name (the
// mission loader) and lists the parameters with their defaults and rules (the schema).

#include <concepts>
#include <string>
#include <string_view>
#include <type_traits>

#include "convoy/common/validation.h"

namespace convoy {

/// What a numeric field must be; check() throws ConfigError with validation.h's messages.
struct FieldRule {
  enum class Kind { kAny, kFinite, kPositive, kNonNegative, kInRange };
  Kind kind = Kind::kAny;
  double lo = 0.0;
  double hi = 0.0;

  void check(std::string_view key, double value) const;
  /// "", "finite", "> 0", ">= 0" or "in [lo, hi]", for the schema.
  std::string describe() const;
};

constexpr FieldRule any_value() {
  return {};
}
constexpr FieldRule finite() {
  return {FieldRule::Kind::kFinite, 0.0, 0.0};
}
constexpr FieldRule positive() {
  return {FieldRule::Kind::kPositive, 0.0, 0.0};
}
constexpr FieldRule non_negative() {
  return {FieldRule::Kind::kNonNegative, 0.0, 0.0};
}
constexpr FieldRule in_range(double lo, double hi) {
  return {FieldRule::Kind::kInRange, lo, hi};
}

namespace detail {
struct NoVisit {
  template <class T>
  void operator()(const char*, T&, FieldRule = {}) const {}
};
}  // namespace detail

/// A struct that lists its fields (see above).
template <class P>
concept HasFields = requires(P& p) {
  P::fields(p, detail::NoVisit{});
};

/// Checks every field of params (recursing into nested structs) against its rule; keys are
/// "<prefix>.<name>". Throws ConfigError for the first that fails, in declaration order.
template <HasFields P>
void check_fields(const std::string& prefix, const P& params) {
  P::fields(params, [&prefix](const char* name, const auto& member, FieldRule rule = {}) {
    using T = std::remove_cvref_t<decltype(member)>;
    const std::string key = prefix + "." + name;
    if constexpr (HasFields<T>) {
      check_fields(key, member);
    } else if constexpr (std::is_arithmetic_v<T> && !std::is_same_v<T, bool>) {
      rule.check(key, static_cast<double>(member));
    }
  });
}

}  // namespace convoy
