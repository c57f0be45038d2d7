#include "convoy/network/impairment.h"

#include <algorithm>
#include <utility>

namespace convoy::network {

namespace {

// Purposes of a link's random streams: each draws its own sequence, so that adding jitter to
// a rule does not change which packets it loses.
enum Purpose : std::uint64_t { kLoss = 1, kJitter = 2, kDuplicate = 3 };

constexpr double kMinBucketBytes = 3000.0;  // two full datagrams of the UDP profiles
constexpr double kBucketSeconds = 0.01;

}  // namespace

Impairment::Impairment(Scenario scenario, std::string self)
    : scenario_(std::move(scenario)), self_(std::move(self)) {
  scenario_.validate();
}

Impairment::RuleState& Impairment::state(std::size_t phase, std::size_t rule,
                                         const std::string& sender) {
  auto& slot = states_[{phase, rule, sender}];
  if (!slot) {
    const auto seed = [&](Purpose p) {
      return link_seed(scenario_.seed, phase, rule, sender.c_str(), self_.c_str(), p);
    };
    slot = std::make_unique<RuleState>(
        RuleState{LossProcess(scenario_.phases[phase].rules[rule].loss, seed(kLoss)),
                  SeededRng(seed(kJitter)), SeededRng(seed(kDuplicate))});
  }
  return *slot;
}

TokenBucket& Impairment::bucket(std::size_t phase, std::size_t rule) {
  auto& slot = buckets_[{phase, rule}];
  if (!slot) {
    const RateCap& cap = scenario_.phases[phase].rules[rule].cap;
    const double share = cap.shared ? static_cast<double>(std::max<std::size_t>(
                                          1, scenario_.phases[phase].rules[rule].cap_senders()))
                                    : 1.0;
    const double rate = cap.rate_bps / 8.0 / share;
    const double burst = cap.bucket_bytes > 0.0 ? cap.bucket_bytes
                                                : std::max(kMinBucketBytes, rate * kBucketSeconds);
    slot = std::make_unique<TokenBucket>(rate, burst, cap.queue_s);
  }
  return *slot;
}

ReceiveVerdict Impairment::on_receive(const std::string& sender, double sim_s, double now_s,
                                      std::size_t bytes) {
  LinkCounters& c = links_[sender];
  ++c.received;
  c.received_bytes += bytes;
  ReceiveVerdict v;
  v.deliver_s = now_s;
  if (sender == self_ || sender == kSimServerHost) return v;
  bool cut = false;
  bool lost = false;
  bool duplicate = false;
  bool reorder = false;
  double delay_s = 0.0;
  for (std::size_t i = 0; i < scenario_.phases.size(); ++i) {
    const Phase& phase = scenario_.phases[i];
    if (!phase.active_at(sim_s)) continue;
    for (std::size_t j = 0; j < phase.rules.size(); ++j) {
      const LinkRule& r = phase.rules[j];
      if (!r.covers(sender, self_)) continue;
      cut |= r.cut;
      // Every covering rule draws for every packet, so each rule's pattern is its own.
      RuleState& s = state(i, j, sender);
      lost |= s.loss.lose();
      if (r.delay.jitter_s > 0.0) {
        delay_s += r.delay.delay_s + (2.0 * s.jitter.uniform() - 1.0) * r.delay.jitter_s;
      } else {
        delay_s += r.delay.delay_s;
      }
      if (r.duplicate_p > 0.0) duplicate |= s.duplicate.uniform() < r.duplicate_p;
      reorder |= r.delay.reorder;
    }
  }
  if (cut) {
    ++c.cut;
    v.fate = ReceiveVerdict::Fate::kCut;
    v.copies = 0;
    return v;
  }
  if (lost) {
    ++c.lost;
    v.fate = ReceiveVerdict::Fate::kLost;
    v.copies = 0;
    return v;
  }
  double deliver_s = now_s + std::max(0.0, delay_s);
  double& last_s = last_delivery_s_[sender];
  if (!reorder) deliver_s = std::max(deliver_s, last_s);
  last_s = std::max(last_s, deliver_s);
  if (deliver_s > now_s) ++c.delayed;
  if (duplicate) {
    ++c.duplicated;
    v.copies = 2;
  }
  v.deliver_s = deliver_s;
  return v;
}

bool Impairment::shaping(double sim_s) const {
  for (const Phase& phase : scenario_.phases) {
    if (!phase.active_at(sim_s)) continue;
    for (const LinkRule& r : phase.rules) {
      if (r.caps(self_)) return true;
    }
  }
  return false;
}

std::optional<double> Impairment::on_send(double sim_s, double now_s, std::size_t bytes) {
  ++sent_.datagrams;
  sent_.bytes += bytes;
  double leave_s = now_s;
  for (std::size_t i = 0; i < scenario_.phases.size(); ++i) {
    const Phase& phase = scenario_.phases[i];
    if (!phase.active_at(sim_s)) continue;
    for (std::size_t j = 0; j < phase.rules.size(); ++j) {
      if (!phase.rules[j].caps(self_)) continue;
      const auto t = bucket(i, j).admit(leave_s, static_cast<double>(bytes));
      if (!t) {
        ++sent_.cap_dropped;
        return std::nullopt;
      }
      leave_s = *t;
    }
  }
  if (leave_s > now_s) ++sent_.shaped;
  return leave_s;
}

}  // namespace convoy::network
