#pragma once
// What one host's network does to its packets under a scenario (pure, seeded, not
// thread-safe: the adapter holds a lock). Links are degraded where they end: every datagram
// this host receives is judged by the rules that cover the link sender -> this host (cut,
// loss, delay, duplication). Caps are applied where they start: everything this host sends
// is shaped by the caps that apply to it. Times: sim_s selects the active phases; now_s and
// the returned times are link time (LinkClock).

#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <tuple>
#include <vector>

#include "convoy/common/seeded_rng.h"
#include "convoy/network/loss_process.h"
#include "convoy/network/scenario.h"
#include "convoy/network/token_bucket.h"

namespace convoy::network {

/// What happens to one received datagram: nothing delivered (cut or lost), or `copies`
/// deliveries at link time `deliver_s` (>= now; 2 copies when duplicated).
struct ReceiveVerdict {
  enum class Fate { kDelivered, kCut, kLost };
  Fate fate = Fate::kDelivered;
  int copies = 1;
  double deliver_s = 0.0;
};

/// Counts of one link (sender -> this host).
struct LinkCounters {
  std::uint64_t received = 0;        ///< datagrams that reached the decorator
  std::uint64_t received_bytes = 0;  ///< their bytes
  std::uint64_t cut = 0;
  std::uint64_t lost = 0;
  std::uint64_t delayed = 0;
  std::uint64_t duplicated = 0;
};

/// Counts of what this host sent (every destination copy counts).
struct SendCounters {
  std::uint64_t datagrams = 0;
  std::uint64_t bytes = 0;
  std::uint64_t shaped = 0;       ///< copies that waited for tokens
  std::uint64_t cap_dropped = 0;  ///< copies dropped by a full cap queue
};

class Impairment {
 public:
  /// `self`: this host's name. Throws ConfigError if the scenario is invalid.
  Impairment(Scenario scenario, std::string self);

  /// A datagram of `bytes` from `sender` ("" if not known yet) arriving at link time now_s.
  ReceiveVerdict on_receive(const std::string& sender, double sim_s, double now_s,
                            std::size_t bytes = 0);

  /// True if some cap applies to what this host sends at sim_s.
  bool shaping(double sim_s) const;
  /// One copy of `bytes` sent at link time now_s: when it may leave, or nothing if the cap's
  /// queue drops it. Counts every copy, shaped or not.
  std::optional<double> on_send(double sim_s, double now_s, std::size_t bytes);

  const std::map<std::string, LinkCounters>& link_counters() const { return links_; }
  const SendCounters& send_counters() const { return sent_; }
  const Scenario& scenario() const { return scenario_; }
  const std::string& self() const { return self_; }

 private:
  // Random state of one rule on one link; created on first use.
  struct RuleState {
    LossProcess loss;
    SeededRng jitter;
    SeededRng duplicate;
  };
  RuleState& state(std::size_t phase, std::size_t rule, const std::string& sender);
  TokenBucket& bucket(std::size_t phase, std::size_t rule);

  Scenario scenario_;
  std::string self_;
  std::map<std::tuple<std::size_t, std::size_t, std::string>, std::unique_ptr<RuleState>> states_;
  std::map<std::pair<std::size_t, std::size_t>, std::unique_ptr<TokenBucket>> buckets_;
  std::map<std::string, double> last_delivery_s_;  ///< per sender, for FIFO links
  std::map<std::string, LinkCounters> links_;
  SendCounters sent_;
};

}  // namespace convoy::network
