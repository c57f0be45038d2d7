#include "convoy/behaviours/collision_avoidance.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <memory>
#include <new>
#include <optional>
#include <string>
#include <vector>

#include "convoy/common/angles.h"
#include "convoy/common/validation.h"
#include "convoy/helm/helm.h"

// Counts heap allocations so that a test can check the tick allocates nothing.
namespace {
long g_allocations = 0;
// Out of line so that the compiler does not pair a visible new with free() and warn.
[[gnu::noinline]] void release(void* p) noexcept {
  std::free(p);
}
}  // namespace

void* operator new(std::size_t size) {
  ++g_allocations;
  if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept {
  release(p);
}
void operator delete(void* p, std::size_t) noexcept {
  release(p);
}

namespace convoy::behaviours {
namespace {

using helm::Contact;
using helm::HelmContext;
using helm::UtilityGrid;

constexpr double kNan = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

Contact contact(const std::string& name, double x_m, double y_m, double heading_deg = 0.0,
                double speed_mps = 0.0, double stamp_s = 0.0) {
  Contact k;
  k.name = name;
  k.x_m = x_m;
  k.y_m = y_m;
  k.heading_deg = heading_deg;
  k.speed_mps = speed_mps;
  k.stamp_s = stamp_s;
  return k;
}

/// Ownship at the origin (unless moved), time 0, and a contact list the behaviour reads.
struct Scene {
  std::vector<Contact> contacts;
  HelmContext ctx;
  UtilityGrid grid;
  Scene() { ctx.contacts = &contacts; }
  helm::BehaviourOutput tick(BhvCollisionAvoidance& bhv) { return bhv.tick(ctx, grid); }
};

BhvCollisionAvoidance make(CollisionAvoidanceParams params = {}) {
  return BhvCollisionAvoidance("avoid", params);
}

// ---- closed-form CPA ------------------------------------------------------------------------

TEST(CpaDistance, HeadOnCollisionIsZero) {
  const Track own{0.0, 0.0, 0.0, 1.0};
  const Track other{0.0, 20.0, 180.0, 1.0};  // meet at (0, 10) at t = 10 s
  EXPECT_NEAR(cpa_distance_m(own, other, 30.0), 0.0, 1e-9);
}

TEST(CpaDistance, HeadOnBeyondHorizonIsRangeAtHorizon) {
  const Track own{0.0, 0.0, 0.0, 1.0};
  const Track other{0.0, 20.0, 180.0, 1.0};
  EXPECT_NEAR(cpa_distance_m(own, other, 5.0), 10.0, 1e-9);  // closing at 2 m/s for 5 s
}

TEST(CpaDistance, ParallelSameSpeedKeepsOffset) {
  const Track own{0.0, 0.0, 45.0, 1.5};
  const Track other{3.0, -3.0, 45.0, 1.5};
  EXPECT_NEAR(cpa_distance_m(own, other, 30.0), std::sqrt(18.0), 1e-9);
}

TEST(CpaDistance, CrossingKnownGeometry) {
  const Track own{0.0, 0.0, 0.0, 1.0};
  // Both reach (0, 10) at t = 10 s.
  EXPECT_NEAR(cpa_distance_m(own, Track{10.0, 10.0, 270.0, 1.0}, 30.0), 0.0, 1e-9);
  // p = (10, 12), v = (-1, -1): t* = 22 / 2 = 11 s, p + v t* = (-1, 1).
  EXPECT_NEAR(cpa_distance_m(own, Track{10.0, 12.0, 270.0, 1.0}, 30.0), std::sqrt(2.0), 1e-9);
}

TEST(CpaDistance, ContactBehindMovingAwayIsCurrentRange) {
  const Track own{0.0, 0.0, 0.0, 1.0};
  EXPECT_NEAR(cpa_distance_m(own, Track{0.0, -10.0, 180.0, 1.0}, 30.0), 10.0, 1e-9);
}

TEST(CpaDistance, RelativeFormEdgeCases) {
  EXPECT_DOUBLE_EQ(relative_cpa_distance_m(3.0, 4.0, 0.0, 0.0, 30.0), 5.0);   // no motion
  EXPECT_DOUBLE_EQ(relative_cpa_distance_m(3.0, 4.0, -3.0, -4.0, 0.0), 5.0);  // no horizon
  EXPECT_DOUBLE_EQ(relative_cpa_distance_m(3.0, 4.0, -3.0, -4.0, -1.0), 5.0);
  EXPECT_DOUBLE_EQ(relative_cpa_distance_m(3.0, 4.0, -3.0, -4.0, 0.5), 2.5);
  EXPECT_DOUBLE_EQ(relative_cpa_distance_m(3.0, 4.0, -3.0, -4.0, 30.0), 0.0);
}

// ---- construction -----------------------------------------------------------------------------

TEST(BhvCollisionAvoidance, RejectsInvalidParams) {
  CollisionAvoidanceParams p;
  p.inner_range_m = 30.0;  // > outer
  EXPECT_THROW(BhvCollisionAvoidance("avoid", p), ConfigError);
  p = {};
  p.max_util_cpa_m = p.min_util_cpa_m;
  EXPECT_THROW(BhvCollisionAvoidance("avoid", p), ConfigError);
  p = {};
  p.horizon_s = kNan;
  EXPECT_THROW(BhvCollisionAvoidance("avoid", p), ConfigError);
  EXPECT_NO_THROW(BhvCollisionAvoidance("avoid", CollisionAvoidanceParams{}));
}

// ---- utility ------------------------------------------------------------------------------------

TEST(BhvCollisionAvoidance, StationaryContactAheadUtility) {
  auto bhv = make();
  Scene scene;
  scene.contacts = {contact("a", 0.0, 8.0)};
  const auto out = scene.tick(bhv);
  ASSERT_TRUE(out.has_objective);
  const UtilityGrid& g = scene.grid;
  // Straight at it: CPA = max(0, 8 - 30 s) over the 30 s horizon.
  EXPECT_FLOAT_EQ(g.at(0, 1), 25.0f);  // CPA 5 m
  for (int s = 2; s < helm::kSpeedCount; ++s) EXPECT_FLOAT_EQ(g.at(0, s), 0.0f) << "speed " << s;
  // Pointing away (range only grows): CPA = current range 8 m = max_util_cpa_m.
  for (int c = 91; c <= 269; ++c) {
    for (int s = 0; s < helm::kSpeedCount; ++s) {
      EXPECT_FLOAT_EQ(g.at(c, s), 100.0f) << "course " << c << " speed " << s;
    }
  }
  // Stopped: the contact stays 8 m away whatever the course.
  EXPECT_FLOAT_EQ(g.at(0, 0), 100.0f);
  // Course 45 at 1 m/s passes at 8 sin 45 = 5.657 m: on the ramp.
  EXPECT_NEAR(g.at(45, 10), 100.0 * (8.0 * std::sin(kPi / 4.0) - 4.0) / 4.0, 1e-3);
  EXPECT_NEAR(g.at(315, 10), g.at(45, 10), 1e-4);
}

TEST(BhvCollisionAvoidance, GridMatchesCpaDistanceEverywhere) {
  auto bhv = make();
  Scene scene;
  scene.ctx.nav.x_m = 3.0;
  scene.ctx.nav.y_m = -2.0;
  scene.contacts = {contact("a", 10.0, 5.0, 250.0, 0.8)};
  ASSERT_TRUE(scene.tick(bhv).has_objective);
  const Track other{10.0, 5.0, 250.0, 0.8};
  for (int s = 0; s < helm::kSpeedCount; ++s) {
    for (int c = 0; c < helm::kCourseCount; ++c) {
      const Track own{3.0, -2.0, helm::course_of(c), helm::speed_of(s)};
      const double cpa = cpa_distance_m(own, other, 30.0);
      const double expected = std::clamp(100.0 * (cpa - 4.0) / 4.0, 0.0, 100.0);
      ASSERT_NEAR(scene.grid.at(c, s), expected, 1e-3) << "course " << c << " speed " << s;
    }
  }
}

TEST(BhvCollisionAvoidance, TwoContactsTakeTheMinimum) {
  Scene a;
  Scene b;
  Scene both;
  a.contacts = {contact("a", 0.0, 8.0)};
  b.contacts = {contact("b", 9.0, -3.0, 300.0, 0.5)};
  both.contacts = {a.contacts[0], b.contacts[0]};
  auto bhv_a = make();
  auto bhv_b = make();
  auto bhv_both = make();
  ASSERT_TRUE(a.tick(bhv_a).has_objective);
  ASSERT_TRUE(b.tick(bhv_b).has_objective);
  ASSERT_TRUE(both.tick(bhv_both).has_objective);
  EXPECT_EQ(bhv_both.active_count(), 2u);
  int differing = 0;
  for (std::size_t i = 0; i < helm::kCellCount; ++i) {
    ASSERT_FLOAT_EQ(both.grid.data()[i], std::min(a.grid.data()[i], b.grid.data()[i]));
    if (a.grid.data()[i] != b.grid.data()[i]) ++differing;
  }
  EXPECT_GT(differing, 0);
  EXPECT_FLOAT_EQ(both.grid.at(0, 10), 0.0f);  // straight at a
}

// ---- weight -------------------------------------------------------------------------------------

TEST(BhvCollisionAvoidance, WeightByRangeOfClosestContact) {
  struct Row {
    double range_m;
    bool has_objective;
    double weight;
  };
  // outer 20, inner 10, priority 200.
  const Row rows[] = {{30.0, false, 0.0},  {20.5, false, 0.0},  {20.0, false, 0.0},
                      {15.0, true, 100.0}, {12.0, true, 160.0}, {10.0, true, 200.0},
                      {5.0, true, 200.0},  {0.0, true, 200.0}};
  for (const Row& row : rows) {
    auto bhv = make();
    Scene scene;
    scene.contacts = {contact("a", row.range_m * 0.6, row.range_m * 0.8)};
    const auto out = scene.tick(bhv);
    EXPECT_EQ(out.has_objective, row.has_objective) << "range " << row.range_m;
    EXPECT_NEAR(out.priority_weight, row.weight, 1e-9) << "range " << row.range_m;
    EXPECT_FALSE(out.all_stop_reason.has_value());
  }
}

TEST(BhvCollisionAvoidance, WeightFollowsTheClosestOfSeveral) {
  auto bhv = make();
  Scene scene;
  scene.contacts = {contact("far", 0.0, 18.0), contact("near", -15.0, 0.0),
                    contact("gone", 40.0, 0.0)};
  const auto out = scene.tick(bhv);
  ASSERT_TRUE(out.has_objective);
  EXPECT_NEAR(out.priority_weight, 100.0, 1e-9);
  EXPECT_EQ(bhv.active_count(), 2u);
  EXPECT_DOUBLE_EQ(bhv.closest_range_m(), 15.0);
}

TEST(BhvCollisionAvoidance, EqualInnerAndOuterIsAStep) {
  CollisionAvoidanceParams p;
  p.inner_range_m = p.outer_range_m;
  auto bhv = make(p);
  Scene scene;
  scene.contacts = {contact("a", 0.0, 19.0)};
  EXPECT_NEAR(scene.tick(bhv).priority_weight, 200.0, 1e-9);
}

// ---- contact hygiene ----------------------------------------------------------------------------

TEST(BhvCollisionAvoidance, StaleContactsAreIgnored) {
  auto bhv = make();
  Scene scene;
  scene.ctx.time_s = 105.0;
  scene.contacts = {contact("a", 0.0, 8.0, 0.0, 0.0, 100.0)};  // age 5 s = timeout: fresh
  EXPECT_TRUE(scene.tick(bhv).has_objective);
  scene.ctx.time_s = 105.1;
  EXPECT_FALSE(scene.tick(bhv).has_objective);
  EXPECT_EQ(bhv.active_count(), 0u);
  EXPECT_FALSE(bhv.tracking("a"));
}

TEST(BhvCollisionAvoidance, NonFiniteContactsAreIgnored) {
  const std::vector<Contact> bad = {contact("x", kNan, 8.0),
                                    contact("y", 0.0, kInf),
                                    contact("h", 0.0, 8.0, kNan),
                                    contact("s", 0.0, 8.0, 0.0, kInf),
                                    contact("t", 0.0, 8.0, 0.0, 0, kNan),
                                    contact("neg", 0.0, 8.0, 0.0, -1.0)};
  for (const Contact& k : bad) {
    auto bhv = make();
    Scene scene;
    scene.contacts = {k};
    EXPECT_FALSE(scene.tick(bhv).has_objective) << k.name;
    scene.contacts.push_back(contact("good", 0.0, -12.0));
    const auto out = scene.tick(bhv);
    EXPECT_TRUE(out.has_objective) << k.name;
    EXPECT_EQ(bhv.active_count(), 1u) << k.name;
    EXPECT_NEAR(out.priority_weight, 160.0, 1e-9) << k.name;
  }
}

TEST(BhvCollisionAvoidance, NonFiniteOwnPositionSaysNothing) {
  auto bhv = make();
  Scene scene;
  scene.contacts = {contact("a", 0.0, 8.0)};
  scene.ctx.nav.x_m = kNan;
  EXPECT_FALSE(scene.tick(bhv).has_objective);
  scene.ctx.nav.x_m = 0.0;
  scene.ctx.time_s = kNan;
  EXPECT_FALSE(scene.tick(bhv).has_objective);
}

TEST(BhvCollisionAvoidance, DeadReckonsAnOldReport) {
  auto bhv = make();
  Scene scene;
  scene.ctx.time_s = 12.0;
  // Reported 2 s ago at 14 m heading south at 2 m/s: now 10 m away, full weight.
  scene.contacts = {contact("a", 0.0, 14.0, 180.0, 2.0, 10.0)};
  const auto out = scene.tick(bhv);
  ASSERT_TRUE(out.has_objective);
  EXPECT_NEAR(bhv.closest_range_m(), 10.0, 1e-9);
  EXPECT_NEAR(out.priority_weight, 200.0, 1e-9);
}

TEST(BhvCollisionAvoidance, ContactsBeyondCompletedAreForgotten) {
  auto bhv = make();
  Scene scene;
  scene.contacts = {contact("a", 0.0, 22.0)};  // never within outer: not tracked
  EXPECT_FALSE(scene.tick(bhv).has_objective);
  EXPECT_FALSE(bhv.tracking("a"));

  scene.contacts = {contact("a", 0.0, 15.0)};
  EXPECT_TRUE(scene.tick(bhv).has_objective);
  EXPECT_TRUE(bhv.tracking("a"));

  scene.contacts = {contact("a", 0.0, 22.0)};  // between outer and completed: still tracked
  EXPECT_FALSE(scene.tick(bhv).has_objective);
  EXPECT_TRUE(bhv.tracking("a"));
  EXPECT_EQ(bhv.tracked_count(), 1u);

  scene.contacts = {contact("a", 0.0, 26.0)};
  EXPECT_FALSE(scene.tick(bhv).has_objective);
  EXPECT_FALSE(bhv.tracking("a"));
  EXPECT_EQ(bhv.tracked_count(), 0u);

  scene.contacts = {contact("a", 0.0, 15.0)};
  scene.tick(bhv);
  scene.contacts.clear();  // no longer reported at all
  scene.tick(bhv);
  EXPECT_FALSE(bhv.tracking("a"));

  scene.contacts = {contact("a", 0.0, 15.0)};
  scene.tick(bhv);
  bhv.on_idle();
  EXPECT_EQ(bhv.tracked_count(), 0u);
}

TEST(BhvCollisionAvoidance, SteadyTickDoesNotAllocate) {
  auto bhv = make();
  Scene scene;
  scene.contacts = {contact("alpha-long-name-beyond-sso", 0.0, 8.0),
                    contact("bravo-long-name-beyond-sso", 5.0, -9.0, 30.0, 1.0),
                    contact("charlie-long-name-beyond-sso", -12.0, 3.0, 100.0, 0.5)};
  const long start = g_allocations;
  ASSERT_TRUE(scene.tick(bhv).has_objective);
  EXPECT_GT(g_allocations, start);  // the first tick copies the names it starts tracking
  const long before = g_allocations;
  for (int i = 0; i < 10; ++i) ASSERT_TRUE(scene.tick(bhv).has_objective);
  EXPECT_EQ(g_allocations, before);
  EXPECT_EQ(bhv.tracked_count(), 3u);
}

// ---- with the helm ------------------------------------------------------------------------------

/// A waypoint-like objective: a course peak and a speed peak, coupled 1:1.
class PeakBehaviour : public helm::Behaviour {
 public:
  PeakBehaviour(double course_deg, double speed_mps, double priority)
      : helm::Behaviour("peak"),
        course_deg_(course_deg),
        speed_mps_(speed_mps),
        priority_(priority) {}
  helm::BehaviourOutput tick(const HelmContext&, UtilityGrid& grid) override {
    grid.set_coupled(helm::course_peak({.centre = course_deg_, .base_width = 180.0}),
                     helm::speed_peak({.centre = speed_mps_, .base_width = 1.0}), 1.0, 1.0);
    return {true, priority_, std::nullopt};
  }

 private:
  double course_deg_;
  double speed_mps_;
  double priority_;
};

TEST(BhvCollisionAvoidance, HelmTurnsAwayFromContactDeadAhead) {
  helm::Helm helm;
  helm.add(std::make_unique<PeakBehaviour>(0.0, 1.0, 100.0));
  auto* avoid =
      helm.add(std::make_unique<BhvCollisionAvoidance>("avoid", CollisionAvoidanceParams{}));
  std::vector<Contact> contacts;
  HelmContext ctx;
  ctx.contacts = &contacts;

  const auto clear = helm.tick(ctx);
  EXPECT_EQ(clear.objectives, 1);
  EXPECT_DOUBLE_EQ(clear.course_deg, 0.0);
  EXPECT_DOUBLE_EQ(clear.speed_mps, 1.0);

  contacts = {contact("a", 0.0, 9.0)};
  const auto d = helm.tick(ctx);
  EXPECT_FALSE(d.all_stop);
  EXPECT_EQ(d.objectives, 2);
  EXPECT_NE(d.course_deg, 0.0);
  const double cpa = cpa_distance_m(Track{0.0, 0.0, d.course_deg, d.speed_mps},
                                    Track{0.0, 9.0, 0.0, 0.0}, avoid->params().horizon_s);
  EXPECT_GE(cpa, avoid->params().min_util_cpa_m);
  EXPECT_GT(d.speed_mps, 0.0);
}

TEST(BhvCollisionAvoidance, IgnoredContactsSayNothing) {
  auto bhv = make();
  bhv.set_ignored({"a"});
  Scene scene;
  scene.contacts = {contact("a", 0.0, 8.0)};
  EXPECT_FALSE(scene.tick(bhv).has_objective);
  scene.contacts.push_back(contact("b", 0.0, -8.0));
  EXPECT_TRUE(scene.tick(bhv).has_objective);  // b still counts
}

TEST(BhvCollisionAvoidance, CommittedTimeTellsOpeningFromParallel) {
  CollisionAvoidanceParams p;
  p.committed_time_s = 3.0;
  auto bhv = make(p);
  Scene scene;
  scene.contacts = {contact("a", 3.0, 0.0)};  // 3 m to starboard, stationary
  ASSERT_TRUE(scene.tick(bhv).has_objective);
  const UtilityGrid& g = scene.grid;
  // Past it (course 0) at 1 m/s: closest now, so judged 3 s ahead at sqrt(3^2 + 3^2) m.
  EXPECT_NEAR(g.at(0, 10), 100.0 * (std::sqrt(18.0) - 4.0) / 4.0, 1e-3);
  // Straight away (course 270) at 1 m/s: opening, judged 3 s ahead at 6 m -> 50.
  EXPECT_NEAR(g.at(270, 10), 50.0f, 1e-3);
  // Closing (course 90, straight at it): the true CPA, 0 m.
  EXPECT_FLOAT_EQ(g.at(90, 10), 0.0f);
  // Without the committed time every opening course scores the current 3 m.
  auto plain = make();
  ASSERT_TRUE(scene.tick(plain).has_objective);
  EXPECT_FLOAT_EQ(scene.grid.at(270, 10), 0.0f);
  EXPECT_FLOAT_EQ(scene.grid.at(0, 10), 0.0f);
}

// Ownship turning the short way from `heading_deg` to `course_deg` at `rate_degps` (on the
// arc), then straight; the contact straight. Minimum range over [0, horizon], sampled finely.
double sampled_turning_cpa(double heading_deg, double course_deg, double speed_mps,
                           double rate_degps, const Track& contact, double horizon_s) {
  const double delta = wrap_deg_180(course_deg - heading_deg);
  const double turn_s = std::abs(delta) / rate_degps;
  double x = 0.0, y = 0.0, best = kInf;
  const double dt = 0.001;
  for (double t = 0.0; t <= horizon_s + 1e-9; t += dt) {
    const double cx =
        contact.x_m + contact.speed_mps * std::sin(deg_to_rad(contact.course_deg)) * t;
    const double cy =
        contact.y_m + contact.speed_mps * std::cos(deg_to_rad(contact.course_deg)) * t;
    best = std::min(best, std::hypot(cx - x, cy - y));
    const double h = heading_deg + (t < turn_s ? delta * t / turn_s : delta);
    x += speed_mps * std::sin(deg_to_rad(h)) * dt;
    y += speed_mps * std::cos(deg_to_rad(h)) * dt;
  }
  return best;
}

TEST(BhvCollisionAvoidance, TurnRateModelsTheTurnToEachCourse) {
  CollisionAvoidanceParams p;
  p.turn_rate_degps = 20.0;
  p.horizon_s = 20.0;
  auto bhv = make(p);
  Scene scene;
  scene.ctx.nav.heading_deg = 30.0;
  scene.contacts = {contact("a", 6.0, 9.0, 200.0, 0.9)};
  ASSERT_TRUE(scene.tick(bhv).has_objective);
  const Track other{6.0, 9.0, 200.0, 0.9};
  int compared = 0;
  for (int c = 0; c < helm::kCourseCount; c += 7) {
    for (int s : {3, 10, 17}) {
      const double cpa =
          sampled_turning_cpa(30.0, helm::course_of(c), helm::speed_of(s), 20.0, other, 20.0);
      // The chord stands in for the arc: within 0.3 m of the sampled arc at these speeds.
      const double expected = std::clamp(100.0 * (cpa - 4.0) / 4.0, 0.0, 100.0);
      EXPECT_NEAR(scene.grid.at(c, s), expected, 100.0 * 0.3 / 4.0)
          << "course " << c << " speed " << s;
      ++compared;
    }
  }
  EXPECT_GT(compared, 100);
  // The course straight ahead needs no turn: the straight-line CPA exactly.
  const double ahead = cpa_distance_m(Track{0.0, 0.0, 30.0, 1.0}, other, 20.0);
  EXPECT_NEAR(scene.grid.at(30, 10), std::clamp(100.0 * (ahead - 4.0) / 4.0, 0.0, 100.0), 1e-3);
}

TEST(BhvCollisionAvoidance, TurnRateMakesTheTurnAcrossTheBowDangerous) {
  // Nearly head-on, the contact 14 m out fine on the starboard bow. In a straight line a hard
  // port turn to 300 passes 8.4 m clear; but turning there at 10 deg/s swings the bow across
  // the contact's track first (1.6 m). The starboard turn to 110 stays clear either way.
  CollisionAvoidanceParams p;
  p.turn_rate_degps = 10.0;
  Scene scene;
  scene.ctx.nav.heading_deg = 20.0;
  scene.contacts = {contact("a", 2.0, 14.0, 210.0, 0.8)};
  auto straight = make();
  ASSERT_TRUE(scene.tick(straight).has_objective);
  EXPECT_FLOAT_EQ(scene.grid.at(300, 13), 100.0f);
  auto turning = make(p);
  ASSERT_TRUE(scene.tick(turning).has_objective);
  EXPECT_FLOAT_EQ(scene.grid.at(300, 13), 0.0f);
  EXPECT_GT(scene.grid.at(110, 13), 80.0f);  // 7.5 m
}

}  // namespace
}  // namespace convoy::behaviours
