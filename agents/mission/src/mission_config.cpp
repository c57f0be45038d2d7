#include "convoy/mission/mission_config.h"

#include <cstdio>
#include <string>

#include "convoy/common/validation.h"

namespace convoy::mission {

namespace {

constexpr double kMaxDurationS = 24.0 * 3600.0;
constexpr double kMaxCoordinateM = 1e6;

std::string quoted(std::string_view text) {
  return quote_value(text);
}

[[noreturn]] void fail_name(const std::string& key, const std::string& name,
                            const std::string& rule) {
  throw ConfigError(key + " = " + quoted(name) + ": " + rule);
}

bool is_name_char(char c) {
  return (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_' ||
         c == '-';
}

void validate_vehicles(const std::vector<VehicleStart>& vehicles) {
  if (vehicles.size() < 2) {
    fail_config("vehicles", static_cast<double>(vehicles.size()), "needs at least 2 vehicles");
  }
  for (std::size_t i = 0; i < vehicles.size(); ++i) {
    const VehicleStart& v = vehicles[i];
    const std::string k = "vehicles[" + std::to_string(i) + "]";
    if (v.name.empty()) fail_name(k + ".name", v.name, "must not be empty");
    for (const char c : v.name) {
      if (!is_name_char(c)) fail_name(k + ".name", v.name, "must use only [A-Za-z0-9_-]");
    }
    for (std::size_t j = 0; j < i; ++j) {
      if (vehicles[j].name == v.name) {
        fail_name(k + ".name", v.name,
                  "must be unique (vehicle " + std::to_string(j) + " has the same name)");
      }
    }
    require_in_range(k + ".x_m", v.x_m, -kMaxCoordinateM, kMaxCoordinateM);
    require_in_range(k + ".y_m", v.y_m, -kMaxCoordinateM, kMaxCoordinateM);
    require_finite(k + ".heading_deg", v.heading_deg);
    if (v.heading_deg < 0.0 || v.heading_deg >= 360.0) {
      fail_config(k + ".heading_deg", v.heading_deg, "must be in [0, 360)");
    }
    require_in_range(k + ".start_s", v.start_s, 0.0, 1e6);
    if (v.home) {
      require_in_range(k + ".home.x_m", v.home->x_m, -kMaxCoordinateM, kMaxCoordinateM);
      require_in_range(k + ".home.y_m", v.home->y_m, -kMaxCoordinateM, kMaxCoordinateM);
    }
  }
}

}  // namespace

std::vector<std::string> ignored_field_warnings(const MissionConfig& m) {
  std::vector<std::string> out;
  const std::string policy = behaviours::to_string(m.policy);
  for (const PolicyScopedField& f : m.policy_scoped) {
    if (f.used_by.empty()) {
      out.push_back(f.where + ": warning: " + f.field + " is ignored: the policy decides it (" +
                    policy + ")");
      continue;
    }
    bool used = false;
    std::string users;
    for (behaviours::Policy p : f.used_by) {
      used = used || p == m.policy;
      users += (users.empty() ? "" : ", ") + std::string(behaviours::to_string(p));
    }
    if (!used) {
      out.push_back(f.where + ": warning: " + f.field + " is not used by policy " + policy +
                    " (only by " + users + ")");
    }
  }
  return out;
}

void MissionConfig::validate() const {
  validate_vehicles(vehicles);
  waypoint.validate();
  convoy_pd.validate();
  baseline.validate();
  collision_avoidance.validate();
  op_region.validate();
  environment.validate();
  comms.validate();
  auction.validate();
  safety_guard.validate();
  require_positive("control_period_s", control_period_s);
  if (control_period_s > 1.0) fail_config("control_period_s", control_period_s, "must be <= 1");
  require_positive("duration_s", duration_s);
  if (duration_s > kMaxDurationS) {
    fail_config("duration_s", duration_s, "must be <= 86400 (24 h)");
  }
  frontseat::FrontseatParams fs = frontseat;
  fs.control_period_s = control_period_s;  // the mission's period is the one that runs
  fs.validate();
  require_non_negative("task_time_s", task_time_s);
  if (task_time_s >= duration_s) fail_config("task_time_s", task_time_s, "must be < duration_s");
}

}  // namespace convoy::mission
