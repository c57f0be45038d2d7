#include "convoy/mission/mission_options.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "convoy/common/seeded_rng.h"
#include "convoy/common/validation.h"

namespace convoy::mission {

namespace {

/// The box vehicles are placed in: the mission's starts' bounding box grown by 10 m, its sides
/// scaled about its centre by `scale`.
struct StartBox {
  double min_x = 0.0, max_x = 0.0, min_y = 0.0, max_y = 0.0;
};

StartBox start_box(const std::vector<VehicleStart>& vehicles, double scale) {
  StartBox b{1e18, -1e18, 1e18, -1e18};
  for (const auto& v : vehicles) {
    b.min_x = std::min(b.min_x, v.x_m);
    b.max_x = std::max(b.max_x, v.x_m);
    b.min_y = std::min(b.min_y, v.y_m);
    b.max_y = std::max(b.max_y, v.y_m);
  }
  const double cx = 0.5 * (b.min_x + b.max_x), cy = 0.5 * (b.min_y + b.max_y);
  const double hx = scale * (0.5 * (b.max_x - b.min_x) + 10.0);
  const double hy = scale * (0.5 * (b.max_y - b.min_y) + 10.0);
  return {cx - hx, cx + hx, cy - hy, cy + hy};
}

/// Adds `count` vehicles in box b, each at least 5 m from every other vehicle (2 m once 1000
/// tries failed), with random headings, named from `names` while it lasts, then vNN by
/// position; deterministic for rng.
void place_vehicles(MissionConfig& m, int count, const StartBox& b, SeededRng& rng,
                    const std::vector<std::string>& names) {
  for (int i = 0; i < count; ++i) {
    for (int attempt = 0;; ++attempt) {
      const double x = b.min_x + (b.max_x - b.min_x) * rng.uniform();
      const double y = b.min_y + (b.max_y - b.min_y) * rng.uniform();
      const double clearance = attempt < 1000 ? 5.0 : 2.0;
      bool clear = true;
      for (const auto& v : m.vehicles) clear &= std::hypot(v.x_m - x, v.y_m - y) >= clearance;
      if (!clear) continue;
      VehicleStart added;
      const std::size_t index = m.vehicles.size();
      if (index < names.size()) {
        added.name = names[index];
      } else {
        char name[16];
        std::snprintf(name, sizeof name, "v%02d", static_cast<int>(index) + 1);
        added.name = name;
      }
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
  if (o.agents && *o.agents < 2) fail_config("agents", *o.agents, "must be >= 2");
  if (o.random_starts) {
    const int n = o.agents ? *o.agents : static_cast<int>(m.vehicles.size());
    const double scale =
        std::sqrt(std::max(1.0, static_cast<double>(n) / static_cast<double>(m.vehicles.size())));
    const StartBox box = start_box(m.vehicles, scale);
    std::vector<std::string> names;
    for (const auto& v : m.vehicles) names.push_back(v.name);
    m.vehicles.clear();
    SeededRng rng(m.seed ^ 0x2545f4914f6cdd1dULL);
    place_vehicles(m, n, box, rng, names);
  } else if (o.agents) {
    const auto n = static_cast<std::size_t>(*o.agents);
    if (n < m.vehicles.size()) {
      m.vehicles.resize(n);
    } else {
      SeededRng rng(m.seed ^ 0x9e3779b97f4a7c15ULL);
      place_vehicles(m, *o.agents - static_cast<int>(m.vehicles.size()), start_box(m.vehicles, 1.0),
                     rng, {});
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
  p.safety_guard = m.safety_guard;
  p.helm_speed_between_steps = m.helm_speed_between_steps;
  for (const auto& v : m.vehicles) {
    if (v.name == name && v.home) p.return_home.home = *v.home;
  }
  return p;
}

}  // namespace convoy::mission
