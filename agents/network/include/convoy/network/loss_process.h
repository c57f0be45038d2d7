#pragma once
// Per-packet loss draws of one link (pure, seeded): Bernoulli or Gilbert-Elliott. The same seed
// and the same packet sequence give the same pattern, on any machine.

#include <cstdint>

#include "convoy/common/seeded_rng.h"
#include "convoy/network/scenario.h"

namespace convoy::network {

class LossProcess {
 public:
  /// Starts in the good state.
  LossProcess(const LossModel& model, std::uint64_t seed);
  /// Draws for the next packet: true if it is lost. A Gilbert-Elliott link first moves its
  /// state, then loses the packet with that state's probability.
  bool lose();
  bool in_bad_state() const { return bad_; }

 private:
  LossModel model_;
  SeededRng rng_;
  bool bad_ = false;
};

/// A 64-bit seed for one purpose of one link, mixed from the scenario's seed and its parts
/// (splitmix64 over FNV-1a of the names), so links draw independent sequences.
std::uint64_t link_seed(std::uint64_t scenario_seed, std::uint64_t a, std::uint64_t b,
                        const char* sender, const char* receiver, std::uint64_t purpose);

}  // namespace convoy::network
