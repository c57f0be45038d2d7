#include "convoy/mission/mission_config.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <string>
#include <vector>

#include "convoy/common/validation.h"

namespace convoy::mission {
namespace {

MissionConfig valid_config() {
  MissionConfig c;
  c.vehicles = {{"abe", 35.56, -2.67, 46.0, 0.0, {}}, {"ben", 46.68, -2.13, 152.0, 0.0, {}}};
  c.waypoint.points = {{-68.0, -136.0}, {47.0, -118.0}, {120.0, -47.0}};
  return c;
}

std::string error_of(const MissionConfig& c) {
  try {
    c.validate();
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "no throw";
}

TEST(MissionConfig, ValidConfigPasses) {
  EXPECT_EQ(error_of(valid_config()), "no throw");
}

TEST(MissionConfig, EdgeValuesPass) {
  MissionConfig c = valid_config();
  c.vehicles[0].heading_deg = 0.0;
  c.vehicles[1].heading_deg = 359.99;
  c.vehicles[1].name = "Ve_hi-cle9";
  c.control_period_s = 1.0;
  c.duration_s = 86400.0;
  c.task_time_s = 0.0;
  EXPECT_EQ(error_of(c), "no throw");
}

TEST(MissionConfig, LeaderSpeedNeedNotEqualNominalSpeed) {
  MissionConfig c = valid_config();
  c.waypoint.speed_mps = 1.0;
  c.convoy_pd.nominal_speed_mps = 1.3;
  EXPECT_EQ(error_of(c), "no throw");
}

struct RuleCase {
  std::function<void(MissionConfig&)> mutate;
  std::string expected;
};

TEST(MissionConfig, CrossFieldRulesNameKeyValueAndRule) {
  const std::vector<RuleCase> cases = {
      {[](MissionConfig& c) { c.vehicles.clear(); }, "vehicles = 0: needs at least 2 vehicles"},
      {[](MissionConfig& c) { c.vehicles.pop_back(); }, "vehicles = 1: needs at least 2 vehicles"},
      {[](MissionConfig& c) { c.vehicles[1].name = ""; },
       "vehicles[1].name = \"\": must not be empty"},
      {[](MissionConfig& c) { c.vehicles[0].name = "a b"; },
       "vehicles[0].name = \"a b\": must use only [A-Za-z0-9_-]"},
      {[](MissionConfig& c) { c.vehicles[0].name = "a\nb"; },
       "vehicles[0].name = \"a\\x0ab\": must use only [A-Za-z0-9_-]"},
      {[](MissionConfig& c) { c.vehicles[1].name = "abe"; },
       "vehicles[1].name = \"abe\": must be unique (vehicle 0 has the same name)"},
      {[](MissionConfig& c) { c.vehicles[1].x_m = NAN; },
       "vehicles[1].x_m = nan: must be a finite number"},
      {[](MissionConfig& c) { c.vehicles[0].y_m = INFINITY; },
       "vehicles[0].y_m = inf: must be a finite number"},
      {[](MissionConfig& c) { c.vehicles[0].heading_deg = NAN; },
       "vehicles[0].heading_deg = nan: must be a finite number"},
      {[](MissionConfig& c) { c.vehicles[1].heading_deg = 400.0; },
       "vehicles[1].heading_deg = 400: must be in [0, 360)"},
      {[](MissionConfig& c) { c.vehicles[1].heading_deg = 360.0; },
       "vehicles[1].heading_deg = 360: must be in [0, 360)"},
      {[](MissionConfig& c) { c.vehicles[1].heading_deg = -1.0; },
       "vehicles[1].heading_deg = -1: must be in [0, 360)"},
      {[](MissionConfig& c) { c.control_period_s = 0.0; }, "control_period_s = 0: must be > 0"},
      {[](MissionConfig& c) { c.control_period_s = 1.5; }, "control_period_s = 1.5: must be <= 1"},
      {[](MissionConfig& c) { c.control_period_s = NAN; },
       "control_period_s = nan: must be a finite number"},
      {[](MissionConfig& c) { c.duration_s = 0.0; }, "duration_s = 0: must be > 0"},
      {[](MissionConfig& c) { c.duration_s = 90000.0; },
       "duration_s = 90000: must be <= 86400 (24 h)"},
      {[](MissionConfig& c) { c.task_time_s = -1.0; }, "task_time_s = -1: must be >= 0"},
      {[](MissionConfig& c) { c.task_time_s = c.duration_s; },
       "task_time_s = 1200: must be < duration_s"},
  };
  for (const RuleCase& rc : cases) {
    MissionConfig c = valid_config();
    rc.mutate(c);
    EXPECT_EQ(error_of(c), rc.expected);
  }
}

TEST(MissionConfig, EveryPartIsValidated) {
  const std::vector<RuleCase> cases = {
      {[](MissionConfig& c) { c.waypoint.laps = 0; }, "waypoint.laps = 0: must be >= 1"},
      {[](MissionConfig& c) { c.waypoint.points.clear(); },
       "waypoint.points = 0: needs at least one point"},
      {[](MissionConfig& c) { c.convoy_pd.kp1 = -1.0; }, "convoy_pd.kp1 = -1: must be >= 0"},
      {[](MissionConfig& c) { c.baseline.capture_range_m = 0.0; },
       "baseline.capture_range_m = 0: must be > 0"},
      {[](MissionConfig& c) { c.collision_avoidance.horizon_s = 0.0; },
       "collision_avoidance.horizon_s = 0: must be > 0"},
      {[](MissionConfig& c) {
         c.op_region.polygon = {{0.0, 0.0}};
       },
       "op_region.polygon = 1: needs at least 3 vertices (or none)"},
      {[](MissionConfig& c) { c.environment.gust_time_constant_s = 0.0; },
       "environment.gust_time_constant_s = 0: must be > 0"},
      {[](MissionConfig& c) { c.comms.drop_fraction = 1.0; },
       "comms.drop_fraction = 1: must be in [0, 1)"},
      {[](MissionConfig& c) { c.auction.turn_radius_m = 0.0; },
       "auction.turn_radius_m = 0: must be in [0.1, 100]"},
  };
  for (const RuleCase& rc : cases) {
    MissionConfig c = valid_config();
    rc.mutate(c);
    EXPECT_EQ(error_of(c), rc.expected);
  }
}

}  // namespace
}  // namespace convoy::mission
