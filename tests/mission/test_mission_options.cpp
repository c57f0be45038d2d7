#include "convoy/mission/mission_options.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "convoy/common/validation.h"
#include "convoy/mission/mission_loader.h"

namespace convoy::mission {
namespace {

MissionConfig stress() {
  return load_mission(std::string(CONVOY_SOURCE_DIR) + "/missions/stress_circuit.pbtxt");
}

/// The closest any vehicle from index `first` on comes to any other.
double min_spacing_m(const MissionConfig& m, std::size_t first = 0) {
  double best = 1e18;
  for (std::size_t i = 0; i < m.vehicles.size(); ++i) {
    for (std::size_t j = std::max(i + 1, first); j < m.vehicles.size(); ++j) {
      best = std::min(best, std::hypot(m.vehicles[i].x_m - m.vehicles[j].x_m,
                                       m.vehicles[i].y_m - m.vehicles[j].y_m));
    }
  }
  return best;
}

TEST(MissionOptions, AgentParamsCarryTheMissionsGuardHelmAndFrontseat) {
  MissionConfig m = stress();
  m.safety_guard.clear_distance_m = 3.5;
  m.safety_guard.unseen_clear_distance_m = 1.5;
  m.helm_speed_between_steps = true;
  m.frontseat.brake_base_pct = 11.0;
  m.control_period_s = 0.2;
  const agent::AgentParams p = agent_params_for(m, "deb");
  EXPECT_EQ(p.name, "deb");
  EXPECT_EQ(p.safety_guard.clear_distance_m, 3.5);
  EXPECT_EQ(p.safety_guard.unseen_clear_distance_m, 1.5);
  EXPECT_TRUE(p.helm_speed_between_steps);
  EXPECT_EQ(p.frontseat.brake_base_pct, 11.0);
  EXPECT_EQ(p.frontseat.control_period_s, 0.2);
  m.helm_speed_between_steps = false;
  EXPECT_FALSE(agent_params_for(m, "deb").helm_speed_between_steps);
}

TEST(MissionOptions, ExtraVehiclesJoinTheMissionsOwnAtFiveMetresOrMore) {
  const MissionConfig base = stress();
  MissionOptions o;
  o.agents = 8;
  const MissionConfig m = apply_options(base, o);
  ASSERT_EQ(m.vehicles.size(), 8u);
  for (std::size_t i = 0; i < base.vehicles.size(); ++i) {
    EXPECT_EQ(m.vehicles[i].name, base.vehicles[i].name);
    EXPECT_EQ(m.vehicles[i].x_m, base.vehicles[i].x_m);
  }
  EXPECT_EQ(m.vehicles[5].name, "v06");
  EXPECT_EQ(m.vehicles[7].name, "v08");
  EXPECT_GE(min_spacing_m(m, base.vehicles.size()), 5.0);  // the mission's own may be closer
  o.agents = 3;
  EXPECT_EQ(apply_options(base, o).vehicles.size(), 3u);
}

TEST(MissionOptions, RandomStartsDrawEveryVehicleFromTheSeedInABoxSizedForTheFleet) {
  const MissionConfig base = stress();
  MissionOptions o;
  o.random_starts = true;
  o.agents = 20;
  o.seed = 4;
  const MissionConfig a = apply_options(base, o);
  ASSERT_EQ(a.vehicles.size(), 20u);
  EXPECT_EQ(a.vehicles[0].name, base.vehicles[0].name);
  EXPECT_EQ(a.vehicles[4].name, base.vehicles[4].name);
  EXPECT_EQ(a.vehicles[5].name, "v06");
  EXPECT_GE(min_spacing_m(a), 5.0);
  // The mission's start box (26.75..46.68 x -27.29..-1.90, grown by 10 m) scaled by sqrt(4).
  for (const VehicleStart& v : a.vehicles) {
    EXPECT_GE(v.x_m, 36.715 - 2.0 * 19.965 - 1e-9);
    EXPECT_LE(v.x_m, 36.715 + 2.0 * 19.965 + 1e-9);
    EXPECT_GE(v.y_m, -14.595 - 2.0 * 22.695 - 1e-9);
    EXPECT_LE(v.y_m, -14.595 + 2.0 * 22.695 + 1e-9);
  }
  const MissionConfig again = apply_options(base, o);
  for (std::size_t i = 0; i < a.vehicles.size(); ++i) {
    EXPECT_EQ(again.vehicles[i].x_m, a.vehicles[i].x_m);
    EXPECT_EQ(again.vehicles[i].heading_deg, a.vehicles[i].heading_deg);
  }
  o.seed = 5;
  EXPECT_NE(apply_options(base, o).vehicles[0].x_m, a.vehicles[0].x_m);
  // The mission's own fleet size: the same names, new places.
  o.agents.reset();
  const MissionConfig five = apply_options(base, o);
  ASSERT_EQ(five.vehicles.size(), base.vehicles.size());
  EXPECT_NE(five.vehicles[0].x_m, base.vehicles[0].x_m);
}

TEST(MissionOptions, TooFewAgentsIsAnError) {
  MissionOptions o;
  o.agents = 1;
  EXPECT_THROW(apply_options(stress(), o), ConfigError);
  o.random_starts = true;
  EXPECT_THROW(apply_options(stress(), o), ConfigError);
}

}  // namespace
}  // namespace convoy::mission
