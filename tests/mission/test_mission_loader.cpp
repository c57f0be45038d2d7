#include "convoy/mission/mission_loader.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "convoy/common/validation.h"

namespace convoy::mission {
namespace {

using behaviours::OpRegionMode;
using behaviours::Point2;
using behaviours::Policy;
using ::testing::HasSubstr;
using ::testing::StartsWith;

const std::string kSourceDir = CONVOY_SOURCE_DIR;

// Lines 1-4 of a valid mission; tests append from line 5.
const std::string kBase =
    "name: \"t\"\n"
    "vehicle { name: \"abe\" x_m: 0 y_m: 0 heading_deg: 0 }\n"
    "vehicle { name: \"ben\" x_m: 5 y_m: 0 heading_deg: 90 }\n"
    "circuit_points: \"0,0 : 10,0 : 10,10\"\n";

std::string parse_error(const std::string& text) {
  try {
    parse_mission(text, "m.pbtxt");
  } catch (const MissionError& e) {
    return e.what();
  }
  return "no throw";
}

std::string load_error(const std::string& path) {
  try {
    load_mission(path);
  } catch (const MissionError& e) {
    return e.what();
  }
  return "no throw";
}

std::string point_error(const std::string& text) {
  try {
    parse_point_string(text, "circuit_points");
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "no throw";
}

void expect_stress_circuit_common(const MissionConfig& c) {
  EXPECT_TRUE(c.baseline.active_convoying);  // the default: as the authors' behaviour ran here
  ASSERT_EQ(c.vehicles.size(), 5u);
  const std::vector<std::string> names = {"abe", "ben", "cal", "deb", "eve"};
  const std::vector<Point2> starts = {
      {35.56, -2.67}, {46.68, -2.13}, {34.14, -27.29}, {26.75, -2.32}, {40.28, -1.90}};
  const std::vector<double> headings = {46.0, 152.0, 290.0, 355.0, 196.0};
  for (std::size_t i = 0; i < 5; ++i) {
    EXPECT_EQ(c.vehicles[i].name, names[i]);
    EXPECT_EQ(c.vehicles[i].x_m, starts[i].x_m);
    EXPECT_EQ(c.vehicles[i].y_m, starts[i].y_m);
    EXPECT_EQ(c.vehicles[i].heading_deg, headings[i]);
  }
  const std::vector<Point2> circuit = {{-68, -136}, {47, -118}, {120, -47}, {93, 10}};
  EXPECT_EQ(c.waypoint.points, circuit);
  EXPECT_EQ(c.waypoint.laps, 2);
  EXPECT_EQ(c.waypoint.speed_mps, 1.2);
  EXPECT_EQ(c.convoy_pd.nominal_speed_mps, 1.2);
  EXPECT_EQ(c.convoy_pd.ideal_range_m, 7.0);
  EXPECT_EQ(c.convoy_pd.point_spacing_m, 1.0);
  EXPECT_EQ(c.convoy_pd.capture_range_m, 2.0);
  EXPECT_EQ(c.convoy_pd.slip_range_m, 10.0);
  EXPECT_EQ(c.convoy_pd.empty_queue_hold_range_m, 30.0);
  EXPECT_TRUE(c.convoy_pd.empty_queue_hold_pivot);  // faces its target while it holds
  EXPECT_EQ(c.convoy_pd.max_lag_m, 20.0);
  EXPECT_EQ(c.policy, Policy::kPdPsc);
  const std::vector<Point2> region = {{-112, -68}, {-78, -153}, {22, -144},
                                      {77, -120},  {141, -48},  {105, 35}};
  EXPECT_EQ(c.op_region.polygon, region);
  EXPECT_EQ(c.op_region.mode, OpRegionMode::kRecover);
  EXPECT_EQ(c.duration_s, 1500.0);
  EXPECT_EQ(c.seed, 1u);
  EXPECT_EQ(c.environment.seed, 1u);
  // The close-quarters set.
  EXPECT_EQ(c.safety_guard.clear_distance_m, 4.0);
  EXPECT_EQ(c.safety_guard.escape_distance_m, 3.0);
  EXPECT_EQ(c.safety_guard.escape_range_m, 5.0);
  EXPECT_EQ(c.safety_guard.unseen_clear_distance_m, 2.0);
  EXPECT_EQ(c.safety_guard.stand_on_clear_distance_m, 3.0);
  EXPECT_EQ(c.safety_guard.contact_turn_time_constant_s, 4.0);
  EXPECT_EQ(c.frontseat.brake_base_pct, 13.0);
  EXPECT_EQ(c.frontseat.brake_pct_per_mps, 26.0);
  EXPECT_TRUE(c.helm_speed_between_steps);
  // Crab-angle compensation.
  EXPECT_EQ(c.frontseat.crab.time_constant_s, 10.0);
  EXPECT_EQ(c.frontseat.crab.max_yaw_rate_degps, 1.5);

  // Gains and the other parts keep the C++ defaults.
  const behaviours::ConvoyPdParams pd;
  EXPECT_EQ(c.convoy_pd.kp1, pd.kp1);
  EXPECT_EQ(c.convoy_pd.kd1, pd.kd1);
  EXPECT_EQ(c.convoy_pd.coupling, pd.coupling);
  EXPECT_EQ(c.convoy_pd.kpc_trail, pd.kpc_trail);
  EXPECT_EQ(c.baseline.ideal_range_m, behaviours::BaselineParams{}.ideal_range_m);
  EXPECT_EQ(c.control_period_s, MissionConfig{}.control_period_s);
  EXPECT_EQ(c.task_time_s, MissionConfig{}.task_time_s);
}

TEST(ShippedMissions, StressCircuitGivesTheConvoyFactsValues) {
  const MissionConfig c = load_mission(kSourceDir + "/missions/stress_circuit.pbtxt");
  EXPECT_EQ(c.name, "stress_circuit");
  expect_stress_circuit_common(c);
  EXPECT_EQ(c.environment.wind_mean_speed_mps, 0.0);
  EXPECT_EQ(c.environment.gust_speed_std_mps, 0.0);
}

TEST(ShippedMissions, FieldWindAddsGustingWind) {
  const MissionConfig c = load_mission(kSourceDir + "/missions/field_wind.pbtxt");
  EXPECT_EQ(c.name, "field_wind");
  expect_stress_circuit_common(c);
  EXPECT_EQ(c.environment.wind_mean_speed_mps, 5.5);
  EXPECT_EQ(c.environment.gust_speed_std_mps, 0.75);
  EXPECT_EQ(c.environment.wind_from_deg, 225.0);
  EXPECT_EQ(c.environment.gust_time_constant_s, 5.0);
  EXPECT_EQ(c.environment.gust_direction_std_deg, 10.0);
  EXPECT_EQ(c.environment.current_east_mps, 0.0);
  EXPECT_EQ(c.environment.current_north_mps, 0.0);
}

TEST(PointString, ParsesSpacesAndNegativeNumbers) {
  const std::vector<Point2> expected = {{-68, -136}, {47, -118}, {120, -47}, {93, 10}};
  EXPECT_EQ(parse_point_string("-68,-136 : 47,-118 : 120,-47 : 93,10", "k"), expected);
  EXPECT_EQ(parse_point_string("-68,-136:47,-118:120,-47:93,10", "k"), expected);
  EXPECT_EQ(parse_point_string("  -68 , -136:47,\t-118 :120,-47:  93,10  ", "k"), expected);
  const std::vector<Point2> fractions = {{0.5, -2.25}, {1e3, -0.0}};
  EXPECT_EQ(parse_point_string("0.5,-2.25:1e3,-0", "k"), fractions);
}

TEST(PointString, BlankTextGivesNoPoints) {
  EXPECT_TRUE(parse_point_string("", "k").empty());
  EXPECT_TRUE(parse_point_string("   ", "k").empty());
}

TEST(PointString, BadTokensNameKeyAndToken) {
  EXPECT_EQ(point_error("1,2 : abc,3"),
            "circuit_points = \"abc,3\": point 2 must be \"x,y\" with two finite numbers");
  EXPECT_EQ(point_error("1,2:3"),
            "circuit_points = \"3\": point 2 must be \"x,y\" with two finite numbers");
  EXPECT_EQ(point_error("1,2,3"),
            "circuit_points = \"1,2,3\": point 1 must be \"x,y\" with two finite numbers");
  EXPECT_EQ(point_error("1,"),
            "circuit_points = \"1,\": point 1 must be \"x,y\" with two finite numbers");
  EXPECT_EQ(point_error("1,2:3,4x"),
            "circuit_points = \"3,4x\": point 2 must be \"x,y\" with two finite numbers");
  EXPECT_EQ(point_error("1,nan"),
            "circuit_points = \"1,nan\": point 1 must be \"x,y\" with two finite numbers");
  EXPECT_EQ(point_error("- 1,2"),
            "circuit_points = \"- 1,2\": point 1 must be \"x,y\" with two finite numbers");
  EXPECT_EQ(point_error("1,2::3,4"), "circuit_points = \"\": point 2 is empty");
  EXPECT_EQ(point_error("1,2 : "), "circuit_points = \"\": point 2 is empty");
}

TEST(MissionLoader, BothCircuitFormsGiveTheSameConfig) {
  const std::string vehicles =
      "vehicle { name: \"abe\" }\n"
      "vehicle { name: \"ben\" x_m: 5 }\n";
  const MissionConfig from_string =
      parse_mission(vehicles +
                        "circuit_points: \"-68,-136 : 47,-118 : 120,-47\"\n"
                        "op_region { polygon_points: \"0,0:10,0:0,10\" }\n",
                    "a.pbtxt");
  const MissionConfig from_points = parse_mission(vehicles +
                                                      "circuit { x_m: -68 y_m: -136 }\n"
                                                      "circuit { x_m: 47 y_m: -118 }\n"
                                                      "circuit { x_m: 120 y_m: -47 }\n"
                                                      "op_region {\n"
                                                      "  polygon { x_m: 0 y_m: 0 }\n"
                                                      "  polygon { x_m: 10 y_m: 0 }\n"
                                                      "  polygon { x_m: 0 y_m: 10 }\n"
                                                      "}\n",
                                                  "b.pbtxt");
  const std::vector<Point2> circuit = {{-68, -136}, {47, -118}, {120, -47}};
  const std::vector<Point2> region = {{0, 0}, {10, 0}, {0, 10}};
  EXPECT_EQ(from_string.waypoint.points, circuit);
  EXPECT_EQ(from_points.waypoint.points, circuit);
  EXPECT_EQ(from_string.op_region.polygon, region);
  EXPECT_EQ(from_points.op_region.polygon, region);
}

TEST(MissionLoader, BothCircuitFormsAtOnceIsAnError) {
  EXPECT_EQ(parse_error(kBase + "circuit { x_m: 1 y_m: 2 }\n"),
            "m.pbtxt:4: circuit_points = \"0,0 : 10,0 : 10,10\": give either circuit points or "
            "circuit_points, not both");
  EXPECT_EQ(parse_error(kBase + "op_region {\n"
                                "  polygon { x_m: 0 y_m: 0 }\n"
                                "  polygon_points: \"0,0:10,0:0,10\"\n"
                                "}\n"),
            "m.pbtxt:7: op_region.polygon_points = \"0,0:10,0:0,10\": give either "
            "op_region.polygon points or op_region.polygon_points, not both");
}

TEST(MissionLoader, BadPointStringReportsItsLine) {
  EXPECT_EQ(parse_error("vehicle { name: \"abe\" }\n"
                        "vehicle { name: \"ben\" }\n"
                        "circuit_points: \"0,0 : 10,x\"\n"),
            "m.pbtxt:3: circuit_points = \"10,x\": point 2 must be \"x,y\" with two finite "
            "numbers");
  EXPECT_EQ(parse_error(kBase + "op_region { polygon_points: \"0,0:1,1:\" }\n"),
            "m.pbtxt:5: op_region.polygon_points = \"\": point 3 is empty");
}

TEST(MissionLoader, AbsentFieldsKeepTheCppDefaults) {
  const MissionConfig c = parse_mission(kBase, "m.pbtxt");
  const MissionConfig d;
  EXPECT_EQ(c.name, "t");
  EXPECT_EQ(c.waypoint.laps, d.waypoint.laps);
  EXPECT_EQ(c.waypoint.speed_mps, d.waypoint.speed_mps);
  EXPECT_EQ(c.waypoint.capture_radius_m, d.waypoint.capture_radius_m);
  EXPECT_EQ(c.policy, d.policy);
  EXPECT_EQ(c.convoy_pd.ideal_range_m, d.convoy_pd.ideal_range_m);
  EXPECT_EQ(c.convoy_pd.kpc_trail, d.convoy_pd.kpc_trail);
  EXPECT_EQ(c.baseline.full_lag_range_m, d.baseline.full_lag_range_m);
  EXPECT_EQ(c.collision_avoidance.outer_range_m, d.collision_avoidance.outer_range_m);
  EXPECT_TRUE(c.op_region.polygon.empty());
  EXPECT_EQ(c.op_region.mode, d.op_region.mode);
  EXPECT_EQ(c.environment.gust_time_constant_s, d.environment.gust_time_constant_s);
  EXPECT_EQ(c.comms.critical_range_m, d.comms.critical_range_m);
  EXPECT_EQ(c.auction.turn_radius_m, d.auction.turn_radius_m);
  EXPECT_EQ(c.control_period_s, d.control_period_s);
  EXPECT_EQ(c.task_time_s, d.task_time_s);
  EXPECT_EQ(c.duration_s, d.duration_s);
  EXPECT_EQ(c.seed, d.seed);
  EXPECT_EQ(c.vehicles[0].heading_deg, 0.0);
}

TEST(MissionLoader, FrontseatCrabKeysLand) {
  const std::string fleet =
      "name: \"crab\"\n"
      "vehicle { name: \"a\" x_m: 0 y_m: 0 heading_deg: 0 }\n"
      "vehicle { name: \"b\" x_m: 5 y_m: 0 heading_deg: 0 }\n"
      "circuit { x_m: 1 y_m: 1 } circuit { x_m: 20 y_m: 3 }\n";
  const MissionConfig c = parse_mission(
      fleet +
          "frontseat { crab_time_constant_s: 8 crab_max_deg: 25 crab_max_drift_mps: 0.6\n"
          "  crab_min_speed_mps: 0.5 crab_max_yaw_rate_degps: 2 crab_min_drift_mps: 0.05\n"
          "  crab_full_drift_mps: 0.2 }\n",
      "crab.pbtxt");
  EXPECT_EQ(c.frontseat.crab.time_constant_s, 8.0);
  EXPECT_EQ(c.frontseat.crab.max_crab_deg, 25.0);
  EXPECT_EQ(c.frontseat.crab.max_drift_mps, 0.6);
  EXPECT_EQ(c.frontseat.crab.min_speed_mps, 0.5);
  EXPECT_EQ(c.frontseat.crab.max_yaw_rate_degps, 2.0);
  EXPECT_EQ(c.frontseat.crab.min_drift_mps, 0.05);
  EXPECT_EQ(c.frontseat.crab.full_drift_mps, 0.2);
  try {
    parse_mission(fleet + "frontseat { crab_time_constant_s: -1 }\n", "crab.pbtxt");
    FAIL() << "accepted a negative crab time constant";
  } catch (const MissionError& e) {
    EXPECT_NE(std::string(e.what()).find("crab.pbtxt:5: frontseat.crab_time_constant_s = -1"),
              std::string::npos)
        << e.what();
  }
}

TEST(MissionLoader, EveryFieldLands) {
  const MissionConfig c = parse_mission(
      "name: \"all\"\n"
      "vehicle { name: \"a-1\" x_m: 1 y_m: 2 heading_deg: 3 }\n"
      "vehicle { name: \"B_2\" x_m: -4 y_m: -5 heading_deg: 359 }\n"
      "circuit { x_m: 1 y_m: 1 } circuit { x_m: 2 y_m: 3 }\n"
      "laps: 3 nominal_speed_mps: 1.1\n"
      "waypoint { capture_radius_m: 2.5 slip_radius_m: 7 lead_distance_m: 5 priority: 110 }\n"
      "policy: BASELINE\n"
      "ideal_range_m: 8 point_spacing_m: 0.5 capture_range_m: 1.5 slip_range_m: 9\n"
      "max_lag_m: 15 max_speed_mps: 1.6 full_stop_range_m: 2.5\n"
      "turn_rate_time_constant_s: 9 empty_queue_speed_fraction: 0.4\n"
      "convoy_course_base_width_deg: 170 convoy_priority: 210\n"
      "gains { kp1: 0.2 kp2: 0.01 kd1: 0.3 kd2: 0.02 coupling: true coupling_case: 3\n"
      "        kpc_lead: 0.01 kdc_lead: 0.02 kpc_trail: 0.04 kdc_trail: 0.03\n"
      "        neighbour_timeout_s: 4 error_publish_period_s: 0.25 }\n"
      "baseline { full_stop_range_m: 1.5 slower_range_m: 6 ideal_range_m: 7.5\n"
      "  faster_range_m: 11 full_lag_range_m: 40 lag_speed_delta_mps: 0.5\n"
      "  lead_speed_window_s: 3 inter_mark_range_m: 2.5 capture_range_m: 2.4 slip_range_m: 14\n"
      "  tail_length_max_m: 12 max_speed_mps: 1.4 course_base_width_deg: 160 priority: 190\n"
      "  active_convoying: false }\n"
      "collision_avoidance { outer_range_m: 22 inner_range_m: 9 completed_range_m: 30\n"
      "  min_util_cpa_m: 3 max_util_cpa_m: 9 horizon_s: 20 contact_timeout_s: 6 priority: 220 }\n"
      "op_region { polygon { x_m: 0 y_m: 0 } polygon { x_m: 9 y_m: 0 } polygon { x_m: 0 y_m: 9 }\n"
      "  mode: RECOVER priority: 310 arm_on_entry: false }\n"
      "environment { current_east_mps: 0.1 current_north_mps: -0.2 wind_mean_speed_mps: 3\n"
      "  wind_from_deg: 90 gust_speed_std_mps: 0.5 gust_direction_std_deg: 5\n"
      "  gust_time_constant_s: 4 air_density_kg_m3: 1.2 }\n"
      "comms { drop_fraction: 0.1 latency_s: 0.2 range_m: 150 critical_range_m: 25 }\n"
      "auction { bid_window_s: 3 rebid_period_s: 1 turn_radius_m: 4 }\n"
      "safety_guard { enabled: false clear_distance_m: 3.5 escape_distance_m: 2.5\n"
      "  escape_range_m: 4.5 unseen_clear_distance_m: 1.5 stand_on_clear_distance_m: 2.5\n"
      "  contact_turn_time_constant_s: 3 }\n"
      "helm_speed_between_steps: true\n"
      "control_period_s: 0.2 task_time_s: 2 duration_s: 900 seed: 42\n",
      "all.pbtxt");
  EXPECT_EQ(c.name, "all");
  ASSERT_EQ(c.vehicles.size(), 2u);
  EXPECT_EQ(c.vehicles[0].name, "a-1");
  EXPECT_EQ(c.vehicles[0].x_m, 1.0);
  EXPECT_EQ(c.vehicles[0].y_m, 2.0);
  EXPECT_EQ(c.vehicles[0].heading_deg, 3.0);
  EXPECT_EQ(c.vehicles[1].name, "B_2");
  EXPECT_EQ(c.vehicles[1].heading_deg, 359.0);
  EXPECT_EQ(c.waypoint.points, (std::vector<Point2>{{1, 1}, {2, 3}}));
  EXPECT_EQ(c.waypoint.laps, 3);
  EXPECT_EQ(c.waypoint.speed_mps, 1.1);
  EXPECT_EQ(c.waypoint.capture_radius_m, 2.5);
  EXPECT_EQ(c.waypoint.slip_radius_m, 7.0);
  EXPECT_EQ(c.waypoint.lead_distance_m, 5.0);
  EXPECT_EQ(c.waypoint.priority, 110.0);
  EXPECT_EQ(c.policy, Policy::kBaseline);

  const behaviours::ConvoyPdParams& pd = c.convoy_pd;
  EXPECT_EQ(pd.nominal_speed_mps, 1.1);
  EXPECT_EQ(pd.ideal_range_m, 8.0);
  EXPECT_EQ(pd.point_spacing_m, 0.5);
  EXPECT_EQ(pd.capture_range_m, 1.5);
  EXPECT_EQ(pd.slip_range_m, 9.0);
  EXPECT_EQ(pd.max_lag_m, 15.0);
  EXPECT_EQ(pd.max_speed_mps, 1.6);
  EXPECT_EQ(pd.full_stop_range_m, 2.5);
  EXPECT_EQ(pd.turn_rate_time_constant_s, 9.0);
  EXPECT_EQ(pd.empty_queue_speed_fraction, 0.4);
  EXPECT_EQ(pd.course_base_width_deg, 170.0);
  EXPECT_EQ(pd.priority, 210.0);
  EXPECT_EQ(pd.kp1, 0.2);
  EXPECT_EQ(pd.kp2, 0.01);
  EXPECT_EQ(pd.kd1, 0.3);
  EXPECT_EQ(pd.kd2, 0.02);
  EXPECT_TRUE(pd.coupling);
  EXPECT_EQ(pd.coupling_case, 3);
  EXPECT_EQ(pd.kpc_lead, 0.01);
  EXPECT_EQ(pd.kdc_lead, 0.02);
  EXPECT_EQ(pd.kpc_trail, 0.04);
  EXPECT_EQ(pd.kdc_trail, 0.03);
  EXPECT_EQ(pd.neighbour_timeout_s, 4.0);
  EXPECT_EQ(pd.error_publish_period_s, 0.25);

  const behaviours::BaselineParams& b = c.baseline;
  EXPECT_EQ(b.full_stop_range_m, 1.5);
  EXPECT_EQ(b.slower_range_m, 6.0);
  EXPECT_EQ(b.ideal_range_m, 7.5);
  EXPECT_EQ(b.faster_range_m, 11.0);
  EXPECT_EQ(b.full_lag_range_m, 40.0);
  EXPECT_EQ(b.lag_speed_delta_mps, 0.5);
  EXPECT_EQ(b.lead_speed_window_s, 3.0);
  EXPECT_EQ(b.inter_mark_range_m, 2.5);
  EXPECT_EQ(b.capture_range_m, 2.4);
  EXPECT_EQ(b.slip_range_m, 14.0);
  EXPECT_EQ(b.tail_length_max_m, 12.0);
  EXPECT_EQ(b.max_speed_mps, 1.4);
  EXPECT_EQ(b.course_base_width_deg, 160.0);
  EXPECT_EQ(b.priority, 190.0);
  EXPECT_FALSE(b.active_convoying);

  const behaviours::CollisionAvoidanceParams& ca = c.collision_avoidance;
  EXPECT_EQ(ca.outer_range_m, 22.0);
  EXPECT_EQ(ca.inner_range_m, 9.0);
  EXPECT_EQ(ca.completed_range_m, 30.0);
  EXPECT_EQ(ca.min_util_cpa_m, 3.0);
  EXPECT_EQ(ca.max_util_cpa_m, 9.0);
  EXPECT_EQ(ca.horizon_s, 20.0);
  EXPECT_EQ(ca.contact_timeout_s, 6.0);
  EXPECT_EQ(ca.priority, 220.0);

  EXPECT_EQ(c.op_region.polygon, (std::vector<Point2>{{0, 0}, {9, 0}, {0, 9}}));
  EXPECT_EQ(c.op_region.mode, OpRegionMode::kRecover);
  EXPECT_EQ(c.op_region.priority, 310.0);
  EXPECT_FALSE(c.op_region.arm_on_entry);  // default true

  const EnvironmentParams& env = c.environment;
  EXPECT_EQ(env.current_east_mps, 0.1);
  EXPECT_EQ(env.current_north_mps, -0.2);
  EXPECT_EQ(env.wind_mean_speed_mps, 3.0);
  EXPECT_EQ(env.wind_from_deg, 90.0);
  EXPECT_EQ(env.gust_speed_std_mps, 0.5);
  EXPECT_EQ(env.gust_direction_std_deg, 5.0);
  EXPECT_EQ(env.gust_time_constant_s, 4.0);
  EXPECT_EQ(env.air_density_kg_m3, 1.2);
  EXPECT_EQ(env.seed, 42u);

  EXPECT_EQ(c.comms.drop_fraction, 0.1);
  EXPECT_EQ(c.comms.latency_s, 0.2);
  EXPECT_EQ(c.comms.range_m, 150.0);
  EXPECT_EQ(c.comms.critical_range_m, 25.0);
  EXPECT_EQ(c.auction.bid_window_s, 3.0);
  EXPECT_EQ(c.auction.rebid_period_s, 1.0);
  EXPECT_EQ(c.auction.turn_radius_m, 4.0);
  EXPECT_FALSE(c.safety_guard.enabled);
  EXPECT_EQ(c.safety_guard.clear_distance_m, 3.5);
  EXPECT_EQ(c.safety_guard.escape_distance_m, 2.5);
  EXPECT_EQ(c.safety_guard.escape_range_m, 4.5);
  EXPECT_EQ(c.safety_guard.unseen_clear_distance_m, 1.5);
  EXPECT_EQ(c.safety_guard.stand_on_clear_distance_m, 2.5);
  EXPECT_EQ(c.safety_guard.contact_turn_time_constant_s, 3.0);
  EXPECT_TRUE(c.helm_speed_between_steps);
  EXPECT_EQ(c.control_period_s, 0.2);
  EXPECT_EQ(c.task_time_s, 2.0);
  EXPECT_EQ(c.duration_s, 900.0);
  EXPECT_EQ(c.seed, 42u);
}

TEST(MissionLoader, PolicyValues) {
  EXPECT_EQ(parse_mission(kBase + "policy: PD\n", "m").policy, Policy::kPd);
  EXPECT_EQ(parse_mission(kBase + "policy: PD_PSC\n", "m").policy, Policy::kPdPsc);
  EXPECT_EQ(parse_error(kBase + "policy: POLICY_UNSPECIFIED\n"),
            "m.pbtxt:5: policy = POLICY_UNSPECIFIED: must be BASELINE, PD or PD_PSC");
  EXPECT_EQ(parse_error(kBase + "policy: 9\n"),
            "m.pbtxt:5: policy = 9: must be BASELINE, PD or PD_PSC");
  EXPECT_EQ(parse_error(kBase + "op_region {\n  mode: MODE_UNSPECIFIED\n}\n"),
            "m.pbtxt:6: op_region.mode = MODE_UNSPECIFIED: must be ALL_STOP or RECOVER");
}

TEST(MissionErrors, SyntaxErrorReportsLineAndColumn) {
  const std::string e = parse_error(
      "name: \"t\"\n"
      "vehicle { name: \"abe\" }\n"
      "vehicle { name: \"ben\" x_m: }\n");
  EXPECT_THAT(e, StartsWith("m.pbtxt:3:"));
  EXPECT_THAT(e, HasSubstr("m.pbtxt:3:28: "));
  EXPECT_EQ(e.find('\n'), std::string::npos);
}

TEST(MissionErrors, UnknownFieldReportsItsLine) {
  const std::string e = parse_error(kBase + "lapz: 2\n");
  // The parser's column is the token after the name.
  EXPECT_EQ(e,
            "m.pbtxt:5:5: Message type \"convoy.mission_pb.Mission\" has no field named "
            "\"lapz\".");
  const std::string nested = parse_error(kBase + "\n\ngains {\n  kp3: 1\n}\n");
  EXPECT_THAT(nested, StartsWith("m.pbtxt:8:"));
  EXPECT_THAT(nested, HasSubstr("\"kp3\""));
}

TEST(MissionErrors, RepeatedSingularFieldIsAnError) {
  EXPECT_THAT(parse_error(kBase + "laps: 2\nlaps: 3\n"), StartsWith("m.pbtxt:6:"));
}

TEST(MissionErrors, WrongValueTypeIsASyntaxError) {
  EXPECT_THAT(parse_error(kBase + "laps: 1.5\n"), StartsWith("m.pbtxt:5:"));
  EXPECT_THAT(parse_error(kBase + "seed: -1\n"), StartsWith("m.pbtxt:5:"));
  EXPECT_THAT(parse_error(kBase + "name: 3\n"), StartsWith("m.pbtxt:5:"));
}

TEST(MissionErrors, BadValueReportsFileLineFieldAndValue) {
  const std::string text =
      "name: \"t\"\n"
      "vehicle { name: \"abe\" }\n"
      "vehicle { name: \"ben\" x_m: 5 }\n"
      "circuit_points: \"0,0 : 10,0 : 10,10\"\n"
      "nominal_speed_mps: 1.2\n"
      "# the laps\n"
      "laps: 0\n";
  EXPECT_EQ(parse_error(text), "m.pbtxt:7: laps = 0: must be >= 1");
}

TEST(MissionErrors, HeadingOutOfRange) {
  EXPECT_EQ(parse_error("circuit_points: \"0,0 : 10,0\"\n"
                        "vehicle { name: \"abe\" }\n"
                        "vehicle { name: \"ben\" heading_deg: 400 }\n"),
            "m.pbtxt:3: vehicle[1].heading_deg = 400: must be in [0, 360)");
}

TEST(MissionErrors, DuplicateVehicleNameReportsTheSecondVehicle) {
  EXPECT_EQ(parse_error("circuit_points: \"0,0 : 10,0\"\n"
                        "vehicle { name: \"abe\" }\n"
                        "vehicle { name: \"ben\" }\n"
                        "vehicle { name: \"abe\" x_m: 3 }\n"),
            "m.pbtxt:4: vehicle[2].name = \"abe\": must be unique (vehicle 0 has the same name)");
  EXPECT_EQ(parse_error("circuit_points: \"0,0 : 10,0\"\n"
                        "vehicle {\n"
                        "  name: \"abe\"\n"
                        "}\n"
                        "vehicle {\n"
                        "  name: \"abe\"\n"
                        "}\n"),
            "m.pbtxt:6: vehicle[1].name = \"abe\": must be unique (vehicle 0 has the same name)");
  EXPECT_EQ(parse_error("circuit_points: \"0,0 : 10,0\"\n"
                        "vehicle { name: \"abe\" }\n"
                        "vehicle { x_m: 1 }\n"),
            "m.pbtxt:3: vehicle[1].name = \"\": must not be empty");
}

TEST(MissionErrors, NanSpeedsAreRejected) {
  EXPECT_EQ(parse_error(kBase + "nominal_speed_mps: nan\n"),
            "m.pbtxt:5: nominal_speed_mps = nan: must be a finite number");
  EXPECT_EQ(parse_error(kBase + "max_speed_mps: nan\n"),
            "m.pbtxt:5: max_speed_mps = nan: must be a finite number");
  EXPECT_EQ(parse_error(kBase + "baseline {\n  max_speed_mps: -inf\n}\n"),
            "m.pbtxt:6: baseline.max_speed_mps = -inf: must be a finite number");
}

TEST(MissionErrors, NestedValueErrorsUseFileFieldNames) {
  EXPECT_EQ(parse_error(kBase + "gains { kp1: -1 }\n"), "m.pbtxt:5: gains.kp1 = -1: must be >= 0");
  EXPECT_EQ(parse_error(kBase + "gains { coupling_case: 4 }\n"),
            "m.pbtxt:5: gains.coupling_case = 4: must be 2 (case II) or 3 (case III)");
  EXPECT_EQ(parse_error(kBase + "environment { wind_mean_speed_mps: 50 }\n"),
            "m.pbtxt:5: environment.wind_mean_speed_mps = 50: must be in [0, 40]");
  EXPECT_EQ(parse_error(kBase + "comms {\n\n  drop_fraction: 1\n}\n"),
            "m.pbtxt:7: comms.drop_fraction = 1: must be in [0, 1)");
  EXPECT_EQ(parse_error(kBase + "convoy_priority: 0\n"),
            "m.pbtxt:5: convoy_priority = 0: must be > 0");
  EXPECT_EQ(parse_error(kBase + "control_period_s: 2\n"),
            "m.pbtxt:5: control_period_s = 2: must be <= 1");
  EXPECT_THAT(parse_error("vehicle { name: \"abe\" }\n"
                          "vehicle { name: \"ben\" }\n"
                          "circuit { x_m: 0 y_m: 0 }\n"
                          "circuit {\n"
                          "  x_m: 2e6\n"
                          "}\n"),
              StartsWith("m.pbtxt:5: circuit[1].x_m = "));
  EXPECT_EQ(parse_error(kBase + "op_region { polygon_points: \"0,0 : 1,1\" }\n"),
            "m.pbtxt:5: op_region.polygon_points = 2: needs at least 3 vertices (or none)");
}

TEST(MissionErrors, RuleBrokenByAnAbsentFieldNamesTheFileOnly) {
  // nominal 1.8 m/s is fine on its own but exceeds the default max_speed_mps of 1.5.
  EXPECT_EQ(parse_error(kBase + "nominal_speed_mps: 1.8\n"),
            "m.pbtxt: max_speed_mps = 1.5: must be >= nominal_speed_mps");
}

TEST(MissionErrors, TooFewVehicles) {
  EXPECT_EQ(parse_error("circuit_points: \"0,0 : 10,0\"\n"),
            "m.pbtxt: vehicle = 0: needs at least 2 vehicles");
  EXPECT_EQ(parse_error("circuit_points: \"0,0 : 10,0\"\nvehicle { name: \"abe\" }\n"),
            "m.pbtxt:2: vehicle = 1: needs at least 2 vehicles");
}

TEST(MissionErrors, MissingCircuit) {
  EXPECT_EQ(parse_error("vehicle { name: \"abe\" }\nvehicle { name: \"ben\" }\n"),
            "m.pbtxt: circuit = 0: needs at least one point");
}

TEST(MissionErrors, MissingFileNamesPathAndReason) {
  EXPECT_EQ(load_error("/nonexistent/dir/x.pbtxt"),
            "/nonexistent/dir/x.pbtxt: cannot open: No such file or directory");
  EXPECT_EQ(load_error(kSourceDir + "/missions"),
            kSourceDir + "/missions: cannot read: Is a directory");
}

// Convexity is a rule of the mission, checked at load with the file's line, not later when a
// behaviour is built.
TEST(MissionErrors, NonConvexOperatingRegionReportsItsLine) {
  const std::string e =
      parse_error(kBase + "policy: PD\n" + "op_region { polygon_points: \"0,0:10,0:2,2:0,10\" }\n");
  EXPECT_THAT(e, StartsWith("m.pbtxt:6: op_region.polygon_points[2] = "));
  EXPECT_THAT(e, HasSubstr("polygon must be convex"));
  const std::string star =
      parse_error(kBase + "op_region {\n  polygon_points: \"0,10:6,-8:-9.5,3:9.5,3:-6,-8\"\n}\n");
  EXPECT_THAT(star, StartsWith("m.pbtxt:6: op_region.polygon_points"));
  EXPECT_THAT(star, HasSubstr("polygon must wind once"));
}

TEST(MissionWarnings, FieldsThePolicyDoesNotUseAreNamedWithTheirLines) {
  MissionConfig c = parse_mission(kBase +
                                      "policy: BASELINE\n"
                                      "gains {\n"
                                      "  kp1: 0.2\n"
                                      "  coupling: true\n"
                                      "  kpc_trail: 0.05\n"
                                      "}\n"
                                      "baseline { ideal_range_m: 8 }\n"
                                      "point_spacing_m: 2\n",
                                  "m.pbtxt");
  EXPECT_THAT(ignored_field_warnings(c),
              ::testing::ElementsAre(
                  "m.pbtxt:7: warning: gains.kp1 is not used by policy baseline (only by pd, "
                  "pd_psc)",
                  "m.pbtxt:8: warning: gains.coupling is ignored: the policy decides it (baseline)",
                  "m.pbtxt:9: warning: gains.kpc_trail is not used by policy baseline (only by "
                  "pd_psc)"));
  c.policy = Policy::kPd;  // as --policy pd would make it
  EXPECT_THAT(ignored_field_warnings(c),
              ::testing::ElementsAre(
                  "m.pbtxt:8: warning: gains.coupling is ignored: the policy decides it (pd)",
                  "m.pbtxt:9: warning: gains.kpc_trail is not used by policy pd (only by pd_psc)",
                  "m.pbtxt:11: warning: baseline.ideal_range_m is not used by policy pd (only by "
                  "baseline)"));
  c.policy = Policy::kPdPsc;
  EXPECT_EQ(ignored_field_warnings(c).size(), 2u);  // coupling and the baseline range
  EXPECT_TRUE(ignored_field_warnings(parse_mission(kBase, "m.pbtxt")).empty());
}

// The schema (idl/mission.proto) and the C++ parameters agree: every field sets parameters of
// its type, and shows their C++ default and rule.
TEST(MissionSchema, EveryFieldSetsParametersWithTheirDefaultsAndRules) {
  const std::vector<SchemaField> schema = mission_schema();
  ASSERT_GT(schema.size(), 80u);
  const auto find = [&schema](const std::string& field) {
    for (const SchemaField& f : schema) {
      if (f.field == field) return f;
    }
    ADD_FAILURE() << field << " not in the schema";
    return SchemaField{};
  };
  const SchemaField kp1 = find("gains.kp1");
  EXPECT_EQ(kp1.keys, std::vector<std::string>{"convoy_pd.kp1"});
  EXPECT_EQ(kp1.type, "double");
  EXPECT_EQ(kp1.default_value, format_value(behaviours::ConvoyPdParams{}.kp1));
  EXPECT_EQ(kp1.rule, ">= 0");
  EXPECT_EQ(kp1.used_by, "pd pd_psc");
  EXPECT_EQ(find("nominal_speed_mps").keys,
            (std::vector<std::string>{"waypoint.speed_mps", "convoy_pd.nominal_speed_mps"}));
  EXPECT_EQ(find("frontseat.heading_kp").keys,
            std::vector<std::string>{"frontseat.heading_pid.kp"});
  EXPECT_EQ(find("policy").default_value, "pd_psc");
  EXPECT_EQ(find("comms.drop_fraction").rule, "finite");
  EXPECT_EQ(find("environment.gust_direction_std_deg").rule, "in [0, 180]");
  for (const SchemaField& f : schema) {
    EXPECT_NE(f.field, "vehicle");  // structure, read by the loader itself
    EXPECT_NE(f.field, "circuit_points");
    EXPECT_FALSE(f.keys.empty()) << f.field;
  }
}

}  // namespace
}  // namespace convoy::mission
