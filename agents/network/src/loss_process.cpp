#include "convoy/network/loss_process.h"

#include "convoy/common/hash.h"

namespace convoy::network {

namespace {

std::uint64_t splitmix64(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

}  // namespace

LossProcess::LossProcess(const LossModel& model, std::uint64_t seed) : model_(model), rng_(seed) {}

bool LossProcess::lose() {
  switch (model_.kind) {
    case LossModel::Kind::kNone: return false;
    case LossModel::Kind::kBernoulli: return rng_.uniform() < model_.p;
    case LossModel::Kind::kGilbertElliott: {
      const double move = rng_.uniform();
      bad_ = bad_ ? !(move < model_.p_bad_to_good) : move < model_.p_good_to_bad;
      return rng_.uniform() < (bad_ ? model_.loss_bad : model_.loss_good);
    }
  }
  return false;
}

std::uint64_t link_seed(std::uint64_t scenario_seed, std::uint64_t a, std::uint64_t b,
                        const char* sender, const char* receiver, std::uint64_t purpose) {
  std::uint64_t h = splitmix64(scenario_seed);
  for (const std::uint64_t part : {a, b, fnv1a_64(sender), fnv1a_64(receiver), purpose}) {
    h = splitmix64(h ^ part);
  }
  return h;
}

}  // namespace convoy::network
