#pragma once
// A network scenario (pure structs): which links of the fleet network are degraded, how, and
// when. Both back-ends read it: the in-process transport decorator (agents/dds) and the kernel
// back-end (scripts/network_kernel.py). Times are sim seconds; rates are bits per sim second,
// so a scenario means the same thing at any time warp.
//
// A host is a vehicle name, "ground_station" or "sim_server". The sim server's fleet traffic is
// the sim clock, simulation infrastructure that the field does not have (every boat has GPS
// time): no rule ever applies to it.

#include <cstdint>
#include <string>
#include <vector>

namespace convoy::network {

/// The host name of every ground station process (console, logger, one-shot commands).
inline constexpr const char* kGroundStationHost = "ground_station";
/// The host name of the sim server, never degraded.
inline constexpr const char* kSimServerHost = "sim_server";

/// Per-packet loss: none, independent (Bernoulli), or bursty (Gilbert-Elliott: a good and a bad
/// state with their own loss probabilities; the state moves once per packet).
struct LossModel {
  enum class Kind { kNone, kBernoulli, kGilbertElliott };
  Kind kind = Kind::kNone;
  double p = 0.0;              ///< Bernoulli: probability a packet is lost, [0, 1]
  double p_good_to_bad = 0.0;  ///< Gilbert-Elliott transition probabilities per packet, [0, 1]
  double p_bad_to_good = 1.0;
  double loss_good = 0.0;  ///< loss probability in each state, [0, 1]
  double loss_bad = 1.0;
  /// Long-run share of packets lost.
  double mean_loss() const;
};

/// A fixed delay plus uniform jitter in [-jitter_s, +jitter_s]. Without reordering a packet
/// never overtakes an earlier one on the same link (it waits for it, as on a FIFO radio).
struct DelayModel {
  double delay_s = 0.0;   ///< sim s, >= 0
  double jitter_s = 0.0;  ///< sim s, in [0, delay_s]
  bool reorder = false;
};

/// A token-bucket cap on what a host transmits (every copy of a datagram to each destination
/// counts). Packets wait for tokens up to queue_s, then are dropped (a tbf's queue).
/// shared: the rate is one channel shared by all the rule's senders in equal parts (a
/// slotted, TDMA-like radio): each sender gets rate_bps / senders.
struct RateCap {
  double rate_bps = 0.0;      ///< bits per sim s, > 0 when the cap is set; 0: no cap
  double bucket_bytes = 0.0;  ///< burst size; 0: 10 ms worth of rate, at least 3000 B
  double queue_s = 0.5;       ///< sim s a packet may wait for tokens
  bool shared = false;
};

/// The conditions on every link from a host of `from` to a host of `to` (both: host names;
/// empty: every host but the sim server). both_ways applies them to the reverse links too.
struct LinkRule {
  std::vector<std::string> from;
  std::vector<std::string> to;
  bool both_ways = false;
  bool cut = false;  ///< every packet dropped (a partition or a one-way cut)
  LossModel loss;
  DelayModel delay;
  double duplicate_p = 0.0;  ///< probability a delivered packet arrives twice, [0, 1]
  RateCap cap;               ///< applies to what the `from` hosts send; `to` must be empty
  int line = 0;              ///< line in the scenario file, for messages (0: unknown)

  /// True if the link sender -> receiver is covered (either way with both_ways).
  bool covers(const std::string& sender, const std::string& receiver) const;
  /// True if `host` is one of the senders the cap applies to.
  bool caps(const std::string& host) const;
  /// Number of senders sharing a shared cap (the `from` list; unknown when empty: 0).
  std::size_t cap_senders() const { return from.size(); }
};

/// Rules active from start_s for duration_s (0: to the end of the run), repeated every period_s
/// (0: once) for repeats starting before until_s (0: no end).
struct Phase {
  double start_s = 0.0;
  double duration_s = 0.0;
  double period_s = 0.0;
  double until_s = 0.0;
  std::vector<LinkRule> rules;
  int line = 0;

  /// True if the phase is active at sim time t_s.
  bool active_at(double t_s) const;
  /// The start (start_s + k * period_s) of the activation that covers t_s; meaningful only
  /// when active_at(t_s).
  double activation_start(double t_s) const;
};

struct Scenario {
  std::string name;
  std::string description;
  std::string source;      ///< file it was read from, for messages
  std::uint64_t seed = 1;  ///< seeds every random draw of every link
  std::vector<Phase> phases;

  /// Every host named by a rule.
  std::vector<std::string> hosts() const;
  /// Throws ConfigError naming the source, line, key and value of the first bad value.
  void validate() const;
};

}  // namespace convoy::network
