#pragma once
// The project's one source of randomness: a seeded 64-bit Mersenne Twister with its own
// uniform and normal transforms, so that a seed gives the same numbers with any standard
// library (std::normal_distribution's output is implementation-defined).

#include <cstdint>
#include <random>

namespace convoy {

class SeededRng {
 public:
  explicit SeededRng(std::uint64_t seed) : engine_(seed) {}

  /// Uniform in [0, 1).
  double uniform();
  /// Standard normal (Box-Muller, both outputs used).
  double normal();

 private:
  std::mt19937_64 engine_;
  bool has_spare_ = false;
  double spare_ = 0.0;
};

}  // namespace convoy
