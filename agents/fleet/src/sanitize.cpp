#include "convoy/fleet/sanitize.h"

#include <cmath>
#include <initializer_list>

namespace convoy::fleet {

namespace {

constexpr double kMaxSpeedMps = 50.0;
constexpr std::size_t kMaxNameLength = 64;
constexpr std::size_t kMaxRoutePoints = 10000;

bool finite_all(std::initializer_list<double> values) {
  for (double v : values) {
    if (!std::isfinite(v)) return false;
  }
  return true;
}

bool coordinate_ok(double v) {
  return std::abs(v) <= kMaxCoordinateM;
}

}  // namespace

bool valid_vehicle_name(const std::string& name) {
  if (name.empty() || name.size() > kMaxNameLength) return false;
  for (char c : name) {
    const bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
                    c == '_' || c == '-';
    if (!ok) return false;
  }
  return true;
}

bool sanitize(const FleetMessage& message, RejectCounters& counters) {
  const auto reject = [](std::uint64_t& counter) {
    ++counter;
    return false;
  };
  struct Visitor {
    RejectCounters& c;
    decltype(reject)& r;
    bool operator()(const TrajectoryPoint& m) const {
      if (!valid_vehicle_name(m.sender) || !valid_vehicle_name(m.recipient)) return r(c.bad_name);
      if (!finite_all(
              {m.x_m, m.y_m, m.seed_time_s, m.speed_mps, m.heading_deg, m.turn_rate_degps})) {
        return r(c.non_finite);
      }
      if (!coordinate_ok(m.x_m) || !coordinate_ok(m.y_m) || m.speed_mps < 0.0 ||
          m.speed_mps > kMaxSpeedMps || std::abs(m.turn_rate_degps) > 360.0) {
        return r(c.out_of_range);
      }
      return true;
    }
    bool operator()(const NeighbourError& m) const {
      if (!valid_vehicle_name(m.vehicle)) return r(c.bad_name);
      if (!finite_all({m.range_error_m, m.speed_error_mps, m.stamp_s})) return r(c.non_finite);
      if (m.rank < 1 || m.rank > 1000 || std::abs(m.range_error_m) > kMaxCoordinateM ||
          std::abs(m.speed_error_mps) > kMaxSpeedMps) {
        return r(c.out_of_range);
      }
      return true;
    }
    bool operator()(const NodeReport& m) const {
      if (!valid_vehicle_name(m.vehicle)) return r(c.bad_name);
      if (!finite_all({m.x_m, m.y_m, m.heading_deg, m.speed_mps, m.stamp_s})) {
        return r(c.non_finite);
      }
      if (!coordinate_ok(m.x_m) || !coordinate_ok(m.y_m) || m.speed_mps < 0.0 ||
          m.speed_mps > kMaxSpeedMps) {
        return r(c.out_of_range);
      }
      return true;
    }
    bool operator()(const Task& m) const {
      if (!valid_vehicle_name(m.issuer)) return r(c.bad_name);
      if (m.kind == TaskKind::kConvoy && !valid_vehicle_name(m.target)) {
        return r(c.bad_name);
      }
      for (const std::string& n : m.chain) {
        if (!valid_vehicle_name(n)) return r(c.bad_name);
      }
      if (!finite_all({m.posted_s, m.speed_mps, m.target_x_m, m.target_y_m})) {
        return r(c.non_finite);
      }
      if (m.points.size() > kMaxRoutePoints || m.chain.size() > 1000 || m.laps < 1 ||
          m.laps > 1000 || m.speed_mps <= 0.0 || m.speed_mps > 2.0 ||
          (m.kind == TaskKind::kWaypoint && m.points.empty())) {
        return r(c.out_of_range);
      }
      for (const Point2& p : m.points) {
        if (!finite_all({p.x_m, p.y_m})) return r(c.non_finite);
        if (!coordinate_ok(p.x_m) || !coordinate_ok(p.y_m)) return r(c.out_of_range);
      }
      return true;
    }
    bool operator()(const Bid& m) const {
      if (!valid_vehicle_name(m.bidder)) return r(c.bad_name);
      if (!finite_all({m.cost_m, m.stamp_s})) return r(c.non_finite);
      if (m.cost_m < 0.0 || m.cost_m > kMaxCoordinateM) return r(c.out_of_range);
      return true;
    }
    bool operator()(const ConvoyStatus& m) const {
      if (!valid_vehicle_name(m.vehicle)) return r(c.bad_name);
      if (!m.target.empty() && !valid_vehicle_name(m.target)) return r(c.bad_name);
      if (!finite_all({m.range_error_m, m.speed_error_mps, m.desired_speed_mps,
                       m.desired_heading_deg, m.stamp_s})) {
        return r(c.non_finite);
      }
      if (m.rank < 0 || m.rank > 1000 || m.queue_length < 0 || m.peers_heard < 0 ||
          m.peers_heard > 100000 || m.behaviours.size() > 1000 || !coordinate_ok(m.range_error_m)) {
        return r(c.out_of_range);
      }
      return true;
    }
    bool operator()(const GroundCommand& m) const {
      if (!m.vehicle.empty() && !valid_vehicle_name(m.vehicle)) return r(c.bad_name);
      if (!std::isfinite(m.stamp_s)) return r(c.non_finite);
      return true;
    }
  };
  return std::visit(Visitor{counters, reject}, message);
}

}  // namespace convoy::fleet
