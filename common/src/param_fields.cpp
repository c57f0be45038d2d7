#include "convoy/common/param_fields.h"

namespace convoy {

void FieldRule::check(std::string_view key, double value) const {
  switch (kind) {
    case Kind::kAny: return;
    case Kind::kFinite: require_finite(key, value); return;
    case Kind::kPositive: require_positive(key, value); return;
    case Kind::kNonNegative: require_non_negative(key, value); return;
    case Kind::kInRange: require_in_range(key, value, lo, hi); return;
  }
}

std::string FieldRule::describe() const {
  switch (kind) {
    case Kind::kAny: return "";
    case Kind::kFinite: return "finite";
    case Kind::kPositive: return "> 0";
    case Kind::kNonNegative: return ">= 0";
    case Kind::kInRange: return "in [" + format_value(lo) + ", " + format_value(hi) + "]";
  }
  return "";
}

}  // namespace convoy
