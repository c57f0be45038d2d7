#include "convoy/sweep/sweep_matrix.h"

#include <cmath>
#include <set>

#include <fmt/core.h>

#include "convoy/common/validation.h"
#include "convoy/fleet/sanitize.h"

namespace convoy::sweep {

void Matrix::validate() const {
  if (circuits.empty()) throw ConfigError("circuit: a matrix needs at least one circuit");
  std::set<std::string> names;
  for (std::size_t i = 0; i < circuits.size(); ++i) {
    const std::string key = fmt::format("circuit[{}]", i);
    const Circuit& c = circuits[i];
    if (!fleet::valid_vehicle_name(c.name)) {
      throw ConfigError(key + ".name = " + quote_value(c.name) +
                        ": not a name ([A-Za-z0-9_-], 1-64)");
    }
    if (!names.insert(c.name).second) {
      throw ConfigError(key + ".name = " + quote_value(c.name) + ": declared twice");
    }
    if (c.points.size() == 1) {
      fail_config(key + ".points", static_cast<double>(c.points.size()), "needs at least 2 points");
    }
  }
  if (agents.empty()) throw ConfigError("agents: a matrix needs at least one fleet size");
  for (std::size_t i = 0; i < agents.size(); ++i) {
    require_in_range(fmt::format("agents[{}]", i), agents[i], 2, 200);
  }
  require_in_range("seed_count", seed_count, 1, 10000);
  if (wind_mps.empty()) throw ConfigError("wind_mps: a matrix needs at least one wind speed");
  for (std::size_t i = 0; i < wind_mps.size(); ++i) {
    require_in_range(fmt::format("wind_mps[{}]", i), wind_mps[i], 0.0, 30.0);
  }
  if (policies.empty()) throw ConfigError("policy: a matrix needs at least one policy");
}

std::vector<Cell> expand(const Matrix& m) {
  std::vector<Cell> cells;
  for (std::size_t c = 0; c < m.circuits.size(); ++c) {
    for (int n : m.agents) {
      for (int s = 0; s < m.seed_count; ++s) {
        for (double w : m.wind_mps) {
          for (behaviours::Policy p : m.policies) {
            cells.push_back({c, n, m.seed_first + static_cast<std::uint64_t>(s), w, p});
          }
        }
      }
    }
  }
  return cells;
}

std::string cell_label(const Matrix& m, const Cell& c) {
  return fmt::format("{}/n{}/s{}/w{:g}/{}", m.circuits.at(c.circuit).name, c.agents, c.seed,
                     c.wind_mps, behaviours::to_string(c.policy));
}

std::string rerun_command(const Matrix& m, const Cell& c) {
  std::string points;
  for (const Point2& p : m.circuits.at(c.circuit).points) {
    points += fmt::format("{}{:g},{:g}", points.empty() ? "" : ":", p.x_m, p.y_m);
  }
  std::string command = "build/bin/convoy_bench --mission " + m.mission_path;
  if (!points.empty()) command += " --waypoints \"" + points + "\"";
  command += fmt::format(" --agents {} --seed {} --random-starts --policy {}", c.agents, c.seed,
                         behaviours::to_string(c.policy));
  command += fmt::format(" --wind-mps {:g}", c.wind_mps);
  return command;
}

}  // namespace convoy::sweep
