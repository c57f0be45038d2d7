#include "convoy/mission/mission_options.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "convoy/common/seeded_rng.h"
#include "convoy/common/validation.h"

namespace convoy::mission {

namespace {

/// Places `count` more vehicles in the start area's box (grown by 10 m), each at least 5 m from
/// every other vehicle, with random headings; deterministic for a seed.
void add_vehicles(MissionConfig& m, int count, std::uint64_t seed) {
  double min_x = 1e18, max_x = -1e18, min_y = 1e18, max_y = -1e18;
  for (const auto& v : m.vehicles) {
    min_x = std::min(min_x, v.x_m);
    max_x = std::max(max_x, v.x_m);
    min_y = std::min(min_y, v.y_m);
    max_y = std::max(max_y, v.y_m);
  }
  min_x -= 10.0;
  max_x += 10.0;
  min_y -= 10.0;
  max_y += 10.0;
  SeededRng rng(seed ^ 0x9e3779b97f4a7c15ULL);
  for (int i = 0; i < count; ++i) {
    for (int attempt = 0;; ++attempt) {
      const double x = min_x + (max_x - min_x) * rng.uniform();
      const double y = min_y + (max_y - min_y) * rng.uniform();
      const double clearance = attempt < 1000 ? 5.0 : 2.0;
      bool clear = true;
      for (const auto& v : m.vehicles) clear &= std::hypot(v.x_m - x, v.y_m - y) >= clearance;
      if (!clear) continue;
      char name[16];
      std::snprintf(name, sizeof name, "v%02d", static_cast<int>(m.vehicles.size()) + 1);
      VehicleStart added;
      added.name = name;
      added.x_m = x;
      added.y_m = y;
      added.heading_deg = std::floor(360.0 * rng.uniform());
      m.vehicles.push_back(added);
      break;
    }
  }
}

}  // namespace

MissionConfig apply_options(const MissionConfig& mission, const MissionOptions& o) {
  MissionConfig m = mission;
  if (o.policy) m.policy = *o.policy;
  if (o.seed) m.seed = *o.seed;
  if (o.waypoints) m.waypoint.points = *o.waypoints;
  if (o.laps) m.waypoint.laps = *o.laps;
  if (o.loss) m.comms.drop_fraction = *o.loss;
  if (o.latency_s) m.comms.latency_s = *o.latency_s;
  if (o.wind_mps) {
    m.environment.wind_mean_speed_mps = *o.wind_mps;
    m.environment.gust_speed_std_mps = 0.14 * *o.wind_mps;
  }
  if (o.agents) {
    if (*o.agents < 2) fail_config("agents", *o.agents, "must be >= 2");
    const auto n = static_cast<std::size_t>(*o.agents);
    if (n < m.vehicles.size()) {
      m.vehicles.resize(n);
    } else {
      add_vehicles(m, *o.agents - static_cast<int>(m.vehicles.size()), m.seed);
    }
  }
  m.environment.seed = m.seed;
  m.validate();
  return m;
}

agent::AgentParams agent_params_for(const MissionConfig& m, const std::string& name) {
  agent::AgentParams p;
  p.name = name;
  p.policy = m.policy;
  p.waypoint = m.waypoint;
  p.convoy_pd = m.convoy_pd;
  p.baseline = m.baseline;
  p.collision_avoidance = m.collision_avoidance;
  p.op_region = m.op_region;
  p.auction = m.auction;
  p.frontseat = m.frontseat;
  p.frontseat.control_period_s = m.control_period_s;
  for (const auto& v : m.vehicles) {
    if (v.name == name && v.home) p.return_home.home = *v.home;
  }
  return p;
}

}  // namespace convoy::mission
