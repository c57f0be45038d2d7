#include "convoy/fleet/memory_bus.h"

#include <algorithm>
#include <cmath>

namespace convoy::fleet {

class MemoryBus::Port : public FleetPort {
 public:
  Port(MemoryBus& bus, std::size_t index, std::string name, PositionFn position)
      : bus_(bus), index_(index), name_(std::move(name)), position_(std::move(position)) {}

  void publish(const FleetMessage& message) override { bus_.send(index_, message); }
  std::vector<FleetMessage> take_inbox() override {
    std::vector<FleetMessage> out;
    out.swap(inbox_);
    return out;
  }

  std::optional<std::pair<double, double>> position() const {
    return position_ ? position_() : std::nullopt;
  }
  std::vector<FleetMessage>& inbox() { return inbox_; }
  const std::string& name() const { return name_; }

 private:
  MemoryBus& bus_;
  std::size_t index_;
  std::string name_;
  PositionFn position_;
  std::vector<FleetMessage> inbox_;
};

MemoryBus::MemoryBus(const CommsParams& params, std::uint64_t seed) : params_(params), rng_(seed) {
  params_.validate();
}

MemoryBus::~MemoryBus() = default;

FleetPort& MemoryBus::connect(const std::string& name, PositionFn position) {
  ports_.push_back(std::make_unique<Port>(*this, ports_.size(), name, std::move(position)));
  return *ports_.back();
}

void MemoryBus::send(std::size_t from, const FleetMessage& message) {
  ++counters_.sent;
  BusCounters& kind = by_kind_[kind_name(message)];
  ++kind.sent;
  const auto from_pos = ports_[from]->position();
  for (std::size_t to = 0; to < ports_.size(); ++to) {
    if (to == from) continue;
    double range = 0.0;
    const auto to_pos = ports_[to]->position();
    if (from_pos && to_pos) {
      range = std::hypot(from_pos->first - to_pos->first, from_pos->second - to_pos->second);
    }
    if (params_.range_m > 0.0 && range > params_.range_m) {
      ++counters_.out_of_range;
      ++kind.out_of_range;
      continue;
    }
    // Always draw, so that the random stream does not depend on geometry.
    const double draw = rng_.uniform();
    const bool critical = from_pos && to_pos && range <= params_.critical_range_m;
    if (!critical && draw < params_.drop_fraction) {
      ++counters_.dropped;
      ++kind.dropped;
      continue;
    }
    if (!link_model_) {
      in_flight_.push_back(InFlight{now_s_ + params_.latency_s, order_++, to, message});
      continue;
    }
    const LinkFate fate = link_model_(ports_[from]->name(), ports_[to]->name(),
                                      estimated_wire_bytes(message), now_s_);
    if (fate.copies <= 0) {
      ++counters_.link_dropped;
      ++kind.link_dropped;
      continue;
    }
    const double deliver_s = std::max(fate.deliver_s, now_s_) + params_.latency_s;
    for (int copy = 0; copy < fate.copies; ++copy) {
      in_flight_.push_back(InFlight{deliver_s, order_++, to, message});
    }
  }
}

void MemoryBus::advance_to(double now_s) {
  now_s_ = std::max(now_s_, now_s);
  if (in_flight_.empty()) return;
  std::stable_sort(in_flight_.begin(), in_flight_.end(), [](const InFlight& a, const InFlight& b) {
    return a.deliver_s != b.deliver_s ? a.deliver_s < b.deliver_s : a.order < b.order;
  });
  std::size_t due = 0;
  while (due < in_flight_.size() && in_flight_[due].deliver_s <= now_s_ + 1e-12) {
    InFlight& f = in_flight_[due];
    const std::size_t bytes = estimated_wire_bytes(f.message);
    counters_.bytes_estimate += bytes;
    ++counters_.delivered;
    BusCounters& kind = by_kind_[kind_name(f.message)];
    ++kind.delivered;
    kind.bytes_estimate += bytes;
    ports_[f.recipient]->inbox().push_back(std::move(f.message));
    ++due;
  }
  in_flight_.erase(in_flight_.begin(), in_flight_.begin() + static_cast<std::ptrdiff_t>(due));
}

std::size_t estimated_wire_bytes(const FleetMessage& message) {
  struct Visitor {
    std::size_t operator()(const TrajectoryPoint& m) const {
      return 8 + m.sender.size() + m.recipient.size() + 4 + 8 + 6 * 8;
    }
    std::size_t operator()(const NeighbourError& m) const { return 4 + m.vehicle.size() + 4 + 24; }
    std::size_t operator()(const NodeReport& m) const { return 8 + m.vehicle.size() + 4 + 5 * 8; }
    std::size_t operator()(const Task& m) const {
      std::size_t n = 32 + m.issuer.size() + m.target.size() + 16 * m.points.size();
      for (const auto& c : m.chain) n += 4 + c.size();
      return n;
    }
    std::size_t operator()(const Bid& m) const { return 4 + 4 + m.bidder.size() + 16; }
    std::size_t operator()(const ConvoyStatus& m) const {
      return 16 + m.vehicle.size() + 4 + m.target.size() + m.behaviours.size() + 48;
    }
    std::size_t operator()(const GroundCommand&) const { return 12; }
  };
  return std::visit(Visitor{}, message);
}

}  // namespace convoy::fleet
