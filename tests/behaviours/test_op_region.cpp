#include "convoy/behaviours/op_region.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "convoy/common/angles.h"
#include "convoy/common/validation.h"
#include "convoy/helm/helm.h"

namespace convoy::behaviours {
namespace {

using helm::HelmContext;
using helm::UtilityGrid;

constexpr double kNan = std::numeric_limits<double>::quiet_NaN();

// Counter-clockwise in x east / y north.
const std::vector<Point2> kSquareCcw = {{0.0, 0.0}, {10.0, 0.0}, {10.0, 10.0}, {0.0, 10.0}};
const std::vector<Point2> kSquareCw = {{0.0, 0.0}, {0.0, 10.0}, {10.0, 10.0}, {10.0, 0.0}};

OpRegionParams region(OpRegionMode mode, std::vector<Point2> polygon = kSquareCcw) {
  OpRegionParams p;
  p.polygon = std::move(polygon);
  p.mode = mode;
  p.arm_on_entry = false;  // most tests start outside on purpose
  return p;
}

struct Scene {
  std::vector<helm::Contact> contacts;
  HelmContext ctx;
  UtilityGrid grid;
  Scene() { ctx.contacts = &contacts; }
  helm::BehaviourOutput at(BhvOpRegion& bhv, double x_m, double y_m) {
    ctx.nav.x_m = x_m;
    ctx.nav.y_m = y_m;
    return bhv.tick(ctx, grid);
  }
};

// ---- geometry -------------------------------------------------------------------------------

TEST(PointInConvexPolygon, BothWindingsAgree) {
  struct Row {
    double x, y;
    bool inside;
  };
  const Row rows[] = {{5.0, 5.0, true},     {0.1, 9.9, true},          {15.0, 5.0, false},
                      {-0.001, 5.0, false}, {5.0, 10.001, false},      {11.0, 11.0, false},
                      {-5.0, -5.0, false},  {5.0, -1e-6, false},       {10.0, 5.0, true},
                      {5.0, 0.0, true},     {0.0, 0.0, true},          {10.0, 10.0, true},
                      {0.0, 10.0, true},    {10.0 + 1e-6, 10.0, false}};
  for (const Row& r : rows) {
    EXPECT_EQ(point_in_convex_polygon(kSquareCcw, r.x, r.y), r.inside) << r.x << ", " << r.y;
    EXPECT_EQ(point_in_convex_polygon(kSquareCw, r.x, r.y), r.inside) << r.x << ", " << r.y;
  }
}

TEST(PointInConvexPolygon, TriangleEdgesAndVertices) {
  const std::vector<Point2> tri = {{0.0, 0.0}, {4.0, 0.0}, {0.0, 4.0}};
  const std::vector<Point2> tri_cw = {{0.0, 0.0}, {0.0, 4.0}, {4.0, 0.0}};
  for (const auto& poly : {tri, tri_cw}) {
    EXPECT_TRUE(point_in_convex_polygon(poly, 1.0, 1.0));
    EXPECT_TRUE(point_in_convex_polygon(poly, 2.0, 2.0));  // on the hypotenuse
    EXPECT_TRUE(point_in_convex_polygon(poly, 4.0, 0.0));  // vertex
    EXPECT_FALSE(point_in_convex_polygon(poly, 2.01, 2.01));
    EXPECT_FALSE(point_in_convex_polygon(poly, 5.0, 0.0));  // on an edge's line, past the vertex
  }
}

TEST(PointInConvexPolygon, DegenerateInputsContainNothing) {
  EXPECT_FALSE(point_in_convex_polygon({}, 0.0, 0.0));
  EXPECT_FALSE(point_in_convex_polygon({{0.0, 0.0}, {1.0, 0.0}}, 0.5, 0.0));
  EXPECT_FALSE(point_in_convex_polygon({{0.0, 0.0}, {1.0, 0.0}, {2.0, 0.0}}, 1.0, 0.0));
  EXPECT_FALSE(point_in_convex_polygon(kSquareCcw, kNan, 5.0));
  EXPECT_FALSE(point_in_convex_polygon(kSquareCcw, 5.0, kNan));
}

TEST(ClosestPointOnBoundary, EdgesVerticesAndInside) {
  EXPECT_EQ(closest_point_on_boundary(kSquareCcw, 15.0, 5.0), (Point2{10.0, 5.0}));
  EXPECT_EQ(closest_point_on_boundary(kSquareCw, 15.0, 5.0), (Point2{10.0, 5.0}));
  EXPECT_EQ(closest_point_on_boundary(kSquareCcw, 12.0, 13.0), (Point2{10.0, 10.0}));
  EXPECT_EQ(closest_point_on_boundary(kSquareCcw, 3.0, -4.0), (Point2{3.0, 0.0}));
  EXPECT_EQ(closest_point_on_boundary(kSquareCcw, 2.0, 5.0), (Point2{0.0, 5.0}));
  EXPECT_EQ(closest_point_on_boundary({{1.0, 2.0}}, 7.0, 7.0), (Point2{1.0, 2.0}));
}

// ---- construction -----------------------------------------------------------------------------

TEST(BhvOpRegion, RejectsInvalidPolygons) {
  EXPECT_THROW(BhvOpRegion("r", region(OpRegionMode::kAllStop, {{0.0, 0.0}, {1.0, 0.0}})),
               ConfigError);
  // Non-convex (a notch at (5, 5)).
  EXPECT_THROW(
      BhvOpRegion("r", region(OpRegionMode::kAllStop,
                              {{0.0, 0.0}, {10.0, 0.0}, {5.0, 5.0}, {10.0, 10.0}, {0.0, 10.0}})),
      ConfigError);
  // Collinear.
  EXPECT_THROW(
      BhvOpRegion("r", region(OpRegionMode::kAllStop, {{0.0, 0.0}, {1.0, 0.0}, {2.0, 0.0}})),
      ConfigError);
  // A pentagram turns the same way at every vertex but winds twice.
  std::vector<Point2> star;
  for (int i = 0; i < 5; ++i) {
    const double a = deg_to_rad(144.0 * i);
    star.push_back({10.0 * std::cos(a), 10.0 * std::sin(a)});
  }
  EXPECT_THROW(BhvOpRegion("r", region(OpRegionMode::kAllStop, star)), ConfigError);
  try {
    BhvOpRegion("r", region(OpRegionMode::kAllStop,
                            {{0.0, 0.0}, {10.0, 0.0}, {5.0, 5.0}, {10.0, 10.0}, {0.0, 10.0}}));
    FAIL() << "no throw";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("op_region.polygon["), std::string::npos) << e.what();
  }
  // Either winding, and a repeated vertex, are fine.
  EXPECT_NO_THROW(BhvOpRegion("r", region(OpRegionMode::kAllStop, kSquareCw)));
  EXPECT_NO_THROW(BhvOpRegion(
      "r", region(OpRegionMode::kAllStop, {{0.0, 0.0}, {10.0, 0.0}, {10.0, 0.0}, {0.0, 10.0}})));
  EXPECT_NO_THROW(BhvOpRegion("r", OpRegionParams{}));
}

// ---- empty region -----------------------------------------------------------------------------

TEST(BhvOpRegion, EmptyPolygonNeverSpeaks) {
  for (const OpRegionMode mode : {OpRegionMode::kAllStop, OpRegionMode::kRecover}) {
    BhvOpRegion bhv("r", region(mode, {}));
    Scene scene;
    for (const double x : {0.0, 1e5, -1e5, kNan}) {
      const auto out = scene.at(bhv, x, 3.0);
      EXPECT_FALSE(out.has_objective);
      EXPECT_FALSE(out.all_stop_reason.has_value());
    }
    EXPECT_TRUE(bhv.contains(1e5, 1e5));
    EXPECT_FALSE(bhv.latched());
  }
}

// ---- all-stop -----------------------------------------------------------------------------------

TEST(BhvOpRegion, AllStopInsideSaysNothing) {
  BhvOpRegion bhv("r", region(OpRegionMode::kAllStop));
  Scene scene;
  for (const auto& [x, y] : {std::pair{5.0, 5.0}, std::pair{10.0, 0.0}, std::pair{0.0, 7.5}}) {
    const auto out = scene.at(bhv, x, y);
    EXPECT_FALSE(out.has_objective);
    EXPECT_FALSE(out.all_stop_reason.has_value());
  }
  EXPECT_FALSE(bhv.latched());
  EXPECT_TRUE(bhv.contains(5.0, 5.0));
  EXPECT_FALSE(bhv.contains(15.0, 5.0));
}

TEST(BhvOpRegion, AllStopOutsideReportsTheReason) {
  BhvOpRegion bhv("r", region(OpRegionMode::kAllStop));
  Scene scene;
  const auto out = scene.at(bhv, 12.34, -5.06);
  EXPECT_FALSE(out.has_objective);
  ASSERT_TRUE(out.all_stop_reason.has_value());
  EXPECT_EQ(*out.all_stop_reason, "outside operating region at (12.3, -5.1)");
  EXPECT_TRUE(bhv.latched());
  EXPECT_EQ(*BhvOpRegion("r2", region(OpRegionMode::kAllStop))
                 .tick(scene.ctx, scene.grid)
                 .all_stop_reason,
            "outside operating region at (12.3, -5.1)");
  BhvOpRegion near_zero("r3", region(OpRegionMode::kAllStop));
  EXPECT_EQ(*scene.at(near_zero, -0.04, 11.0).all_stop_reason,
            "outside operating region at (0.0, 11.0)");
}

TEST(BhvOpRegion, AllStopLatchesUntilReset) {
  BhvOpRegion bhv("r", region(OpRegionMode::kAllStop));
  Scene scene;
  ASSERT_TRUE(scene.at(bhv, -2.0, 5.0).all_stop_reason.has_value());
  // Drifted back in: still stopped, still naming where it left.
  for (int i = 0; i < 3; ++i) {
    const auto out = scene.at(bhv, 5.0, 5.0);
    ASSERT_TRUE(out.all_stop_reason.has_value());
    EXPECT_EQ(*out.all_stop_reason, "outside operating region at (-2.0, 5.0)");
    EXPECT_FALSE(out.has_objective);
  }
  // The latch survives the life-cycle hooks.
  bhv.on_idle();
  bhv.on_run_start();
  EXPECT_TRUE(scene.at(bhv, 5.0, 5.0).all_stop_reason.has_value());

  bhv.reset();
  EXPECT_FALSE(bhv.latched());
  EXPECT_FALSE(scene.at(bhv, 5.0, 5.0).all_stop_reason.has_value());
  // Outside again after the reset: latches anew with the new position.
  EXPECT_EQ(*scene.at(bhv, 5.0, 20.0).all_stop_reason, "outside operating region at (5.0, 20.0)");
  EXPECT_TRUE(bhv.latched());
}

TEST(BhvOpRegion, AllStopOnUnknownPosition) {
  BhvOpRegion bhv("r", region(OpRegionMode::kAllStop));
  Scene scene;
  const auto out = scene.at(bhv, kNan, 5.0);
  ASSERT_TRUE(out.all_stop_reason.has_value());
  EXPECT_NE(out.all_stop_reason->find("nan"), std::string::npos) << *out.all_stop_reason;
}

TEST(BhvOpRegion, HelmStopsWithTheReason) {
  helm::Helm helm;
  helm.add(std::make_unique<BhvOpRegion>("region", region(OpRegionMode::kAllStop)));
  HelmContext ctx;
  std::vector<helm::Contact> contacts;
  ctx.contacts = &contacts;
  ctx.nav.x_m = 30.0;
  ctx.nav.y_m = 5.0;
  const auto d = helm.tick(ctx);
  EXPECT_TRUE(d.all_stop);
  EXPECT_DOUBLE_EQ(d.speed_mps, 0.0);
  EXPECT_EQ(d.all_stop_reason, "outside operating region at (30.0, 5.0)");
}

// ---- recover ------------------------------------------------------------------------------------

/// Index of the grid's maximum (lowest speed, then lowest course, on ties).
std::pair<int, int> argmax(const UtilityGrid& g) {
  const float* best = std::max_element(g.data(), g.data() + helm::kCellCount);
  const auto i = static_cast<int>(best - g.data());
  return {i % helm::kCourseCount, i / helm::kCourseCount};
}

TEST(BhvOpRegion, RecoverSteersAtTheClosestBoundaryPoint) {
  BhvOpRegion bhv("r", region(OpRegionMode::kRecover));
  Scene scene;
  auto out = scene.at(bhv, 15.0, 5.0);
  ASSERT_TRUE(out.has_objective);
  EXPECT_DOUBLE_EQ(out.priority_weight, 300.0);
  EXPECT_FALSE(out.all_stop_reason.has_value());
  EXPECT_EQ(argmax(scene.grid), (std::pair{270, helm::speed_index_of(1.0)}));
  EXPECT_FLOAT_EQ(scene.grid.at(270, 10), 100.0f);
  EXPECT_FLOAT_EQ(scene.grid.at(90, 0), 0.0f);

  out = scene.at(bhv, 14.0, 14.0);  // nearest the corner (10, 10): south-west
  ASSERT_TRUE(out.has_objective);
  EXPECT_EQ(argmax(scene.grid).first, 225);
  EXPECT_FALSE(bhv.latched());
}

TEST(BhvOpRegion, RecoverToleranceFlattensThePeakAroundTheWayBack) {
  OpRegionParams p = region(OpRegionMode::kRecover);
  p.recover_course_tolerance_deg = 60.0;
  BhvOpRegion bhv("r", p);
  Scene scene;
  ASSERT_TRUE(scene.at(bhv, 15.0, 5.0).has_objective);  // way back: 270
  const int speed = helm::speed_index_of(1.0);
  for (const int course : {210, 240, 270, 300, 330}) {
    EXPECT_FLOAT_EQ(scene.grid.at(course, speed), scene.grid.at(270, speed)) << course;
  }
  // Beyond it, linear to 0 at 180 deg off: 90 deg off is 30 of the remaining 120 down.
  EXPECT_LT(scene.grid.at(180, speed), scene.grid.at(210, speed));
  EXPECT_NEAR(scene.grid.at(180, speed) / scene.grid.at(270, speed), 2.0 / 3.0 * 0.75 + 1.0 / 3.0,
              0.02);
  EXPECT_FLOAT_EQ(scene.grid.at(90, 0), 0.0f);

  p.recover_course_tolerance_deg = 90.0;
  EXPECT_THROW(BhvOpRegion("r", p), ConfigError);
  p.recover_course_tolerance_deg = -1.0;
  EXPECT_THROW(BhvOpRegion("r", p), ConfigError);
}

TEST(BhvOpRegion, RecoverInsideOrUnknownSaysNothing) {
  BhvOpRegion bhv("r", region(OpRegionMode::kRecover, kSquareCw));
  Scene scene;
  for (const auto& [x, y] : {std::pair{5.0, 5.0}, std::pair{0.0, 0.0}, std::pair{kNan, 5.0}}) {
    const auto out = scene.at(bhv, x, y);
    EXPECT_FALSE(out.has_objective);
    EXPECT_FALSE(out.all_stop_reason.has_value());
  }
}

/// A waypoint-like objective pointing away from the region.
class PeakBehaviour : public helm::Behaviour {
 public:
  PeakBehaviour(double course_deg, double priority)
      : helm::Behaviour("peak"), course_deg_(course_deg), priority_(priority) {}
  helm::BehaviourOutput tick(const HelmContext&, UtilityGrid& grid) override {
    grid.set_coupled(helm::course_peak({.centre = course_deg_, .base_width = 180.0}),
                     helm::speed_peak({.centre = 1.2, .base_width = 1.0}), 1.0, 1.0);
    return {true, priority_, std::nullopt};
  }

 private:
  double course_deg_;
  double priority_;
};

TEST(BhvOpRegion, HelmRecoverPointsBackInside) {
  helm::Helm helm;
  helm.add(std::make_unique<PeakBehaviour>(90.0, 100.0));
  helm.add(std::make_unique<BhvOpRegion>("region", region(OpRegionMode::kRecover)));
  HelmContext ctx;
  std::vector<helm::Contact> contacts;
  ctx.contacts = &contacts;
  ctx.nav.x_m = 12.0;
  ctx.nav.y_m = 4.0;
  const auto d = helm.tick(ctx);
  EXPECT_FALSE(d.all_stop);
  EXPECT_EQ(d.objectives, 2);
  EXPECT_GT(d.speed_mps, 0.0);
  EXPECT_LT(std::abs(wrap_deg_180(d.course_deg - 270.0)), 5.0);
  const double rad = deg_to_rad(d.course_deg);
  EXPECT_TRUE(
      point_in_convex_polygon(kSquareCcw, 12.0 + 3.0 * std::sin(rad), 4.0 + 3.0 * std::cos(rad)));

  // With a tolerance, another objective picks among the courses that head back in.
  helm::Helm tolerant;
  tolerant.add(std::make_unique<PeakBehaviour>(220.0, 100.0));
  OpRegionParams p = region(OpRegionMode::kRecover);
  p.recover_course_tolerance_deg = 60.0;
  tolerant.add(std::make_unique<BhvOpRegion>("region", p));
  EXPECT_DOUBLE_EQ(tolerant.tick(ctx).course_deg, 220.0);
  helm::Helm strict;
  strict.add(std::make_unique<PeakBehaviour>(220.0, 100.0));
  strict.add(std::make_unique<BhvOpRegion>("region", region(OpRegionMode::kRecover)));
  EXPECT_GT(strict.tick(ctx).course_deg, 250.0);

  ctx.nav.x_m = 5.0;  // inside: only the waypoint-like objective speaks
  const auto inside = helm.tick(ctx);
  EXPECT_EQ(inside.objectives, 1);
  EXPECT_DOUBLE_EQ(inside.course_deg, 90.0);
}

TEST(BhvOpRegion, ArmOnEntryIgnoresAStartOutsideUntilTheVehicleIsIn) {
  OpRegionParams p = region(OpRegionMode::kAllStop);
  p.arm_on_entry = true;
  BhvOpRegion bhv("r", p);
  Scene scene;
  EXPECT_FALSE(scene.at(bhv, -5.0, 5.0).all_stop_reason);  // starts outside: not armed
  EXPECT_FALSE(scene.at(bhv, 5.0, 5.0).all_stop_reason);   // enters: armed
  EXPECT_TRUE(scene.at(bhv, 15.0, 5.0).all_stop_reason);   // leaves: all-stop
  EXPECT_TRUE(bhv.latched());
}

}  // namespace
}  // namespace convoy::behaviours
