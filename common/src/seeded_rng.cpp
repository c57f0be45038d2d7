#include "convoy/common/seeded_rng.h"

#include <cmath>

#include "convoy/common/angles.h"

namespace convoy {

double SeededRng::uniform() {
  // 53 random bits map exactly onto the doubles of [0, 1).
  return static_cast<double>(engine_() >> 11) * 0x1.0p-53;
}

double SeededRng::normal() {
  if (has_spare_) {
    has_spare_ = false;
    return spare_;
  }
  const double u1 = 1.0 - uniform();  // (0, 1]: log is finite
  const double u2 = uniform();
  const double radius = std::sqrt(-2.0 * std::log(u1));
  spare_ = radius * std::sin(2.0 * kPi * u2);
  has_spare_ = true;
  return radius * std::cos(2.0 * kPi * u2);
}

}  // namespace convoy
