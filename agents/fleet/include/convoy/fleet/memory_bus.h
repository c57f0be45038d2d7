#pragma once
// In-memory fleet bus for single-process runs on a virtual clock, with a seeded comms model
// (comms_params.h): for each recipient a message is blocked beyond range_m, dropped at random
// with probability drop_fraction unless sender and recipient are within critical_range_m, and
// delivered latency_s after it was sent. Delivery order is (delivery time, send order), so a
// run is deterministic for a given seed. Endpoints without a position (a shore station) are
// never range-limited. A link model (set_link_model) may further drop, delay or duplicate what
// passes those rules, per link (a network scenario's partitions and impairments).

#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "convoy/common/seeded_rng.h"
#include "convoy/fleet/comms_params.h"
#include "convoy/fleet/fleet_port.h"

namespace convoy::fleet {

/// Where an endpoint is now, for the range model; nullopt = no position (always in range).
using PositionFn = std::function<std::optional<std::pair<double, double>>()>;

struct BusCounters {
  std::uint64_t sent = 0;       ///< publish() calls
  std::uint64_t delivered = 0;  ///< per-recipient deliveries
  std::uint64_t dropped = 0;    ///< per-recipient random drops
  std::uint64_t out_of_range = 0;
  std::uint64_t link_dropped = 0;    ///< per-recipient drops by the link model
  std::uint64_t bytes_estimate = 0;  ///< rough wire size of delivered messages
};

/// What the link model does to one message on one link: `copies` deliveries (0: dropped) at
/// deliver_s (sim s, not before it was sent).
struct LinkFate {
  int copies = 1;
  double deliver_s = 0.0;
};
/// The link model: the message's fate on the link `from` -> `to` (endpoint names as
/// connected), of about `bytes` on the wire, sent at now_s.
using LinkModel = std::function<LinkFate(const std::string& from, const std::string& to,
                                         std::size_t bytes, double now_s)>;

class MemoryBus {
 public:
  MemoryBus(const CommsParams& params, std::uint64_t seed);  ///< validates params
  ~MemoryBus();

  /// Adds an endpoint; the returned port stays valid while the bus lives.
  FleetPort& connect(const std::string& name, PositionFn position = {});

  /// Applies `model` to every message that passes the comms model (after its latency).
  void set_link_model(LinkModel model) { link_model_ = std::move(model); }

  /// Moves every message due by now_s into its recipients' inboxes.
  void advance_to(double now_s);

  const BusCounters& counters() const { return counters_; }
  /// Counters per message kind name.
  const std::map<std::string, BusCounters>& counters_by_kind() const { return by_kind_; }

 private:
  class Port;
  struct InFlight {
    double deliver_s;
    std::uint64_t order;
    std::size_t recipient;
    FleetMessage message;
  };
  void send(std::size_t from, const FleetMessage& message);

  CommsParams params_;
  LinkModel link_model_;
  SeededRng rng_;
  double now_s_ = 0.0;
  std::uint64_t order_ = 0;
  std::vector<std::unique_ptr<Port>> ports_;
  std::vector<InFlight> in_flight_;
  BusCounters counters_;
  std::map<std::string, BusCounters> by_kind_;
};

/// Rough encoded size of a message in bytes (CDR-like: 8 per double, strings by length).
std::size_t estimated_wire_bytes(const FleetMessage& message);

}  // namespace convoy::fleet
