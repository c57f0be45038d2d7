#include "convoy/helm/helm.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "convoy/helm/behaviour.h"
#include "convoy/helm/decision_domain.h"

namespace convoy::helm {
namespace {

/// A course peak (linear over +-180 deg) coupled with a speed peak, at a fixed weight.
class PeakBehaviour : public Behaviour {
 public:
  PeakBehaviour(std::string name, double course_deg, double speed_mps, double weight)
      : Behaviour(std::move(name)), course_(course_deg), speed_(speed_mps), weight_(weight) {}

  BehaviourOutput tick(const HelmContext&, UtilityGrid& grid) override {
    ++ticks;
    grid.set_coupled(course_peak({course_, 0.0, 180.0, 0.0}), speed_peak({speed_, 0.0, 1.0, 0.0}),
                     1.0, 1.0);
    BehaviourOutput out;
    out.has_objective = true;
    out.priority_weight = weight_;
    return out;
  }
  void on_run_start() override {
    ++starts;
    ticks_at_last_start = ticks;
  }
  void on_idle() override { ++idles; }

  int ticks = 0;
  int starts = 0;
  int idles = 0;
  int ticks_at_last_start = -1;

 private:
  double course_;
  double speed_;
  double weight_;
};

/// A grid that is 0 except at the given cells.
class CellsBehaviour : public Behaviour {
 public:
  struct Cell {
    int course;
    int speed;
    float value;
  };
  explicit CellsBehaviour(std::vector<Cell> cells, float background = 0.0f)
      : Behaviour("cells"), cells_(std::move(cells)), background_(background) {}

  BehaviourOutput tick(const HelmContext&, UtilityGrid& grid) override {
    grid.fill(background_);
    for (const Cell& c : cells_) grid.at(c.course, c.speed) = c.value;
    BehaviourOutput out;
    out.has_objective = true;
    out.priority_weight = 100.0;
    return out;
  }

 private:
  std::vector<Cell> cells_;
  float background_;
};

/// Says nothing, or demands all-stop.
class QuietBehaviour : public Behaviour {
 public:
  explicit QuietBehaviour(std::optional<std::string> reason = std::nullopt,
                          bool has_objective = false, double weight = 0.0)
      : Behaviour("quiet"), reason_(std::move(reason)), has_(has_objective), weight_(weight) {}

  BehaviourOutput tick(const HelmContext&, UtilityGrid& grid) override {
    if (has_) grid.fill(100.0f);
    BehaviourOutput out;
    out.has_objective = has_;
    out.priority_weight = weight_;
    out.all_stop_reason = reason_;
    return out;
  }

 private:
  std::optional<std::string> reason_;
  bool has_;
  double weight_;
};

/// Completes itself on its n-th tick.
class FinishingBehaviour : public PeakBehaviour {
 public:
  explicit FinishingBehaviour(int n) : PeakBehaviour("finishing", 45.0, 1.0, 100.0), n_(n) {}
  BehaviourOutput tick(const HelmContext& ctx, UtilityGrid& grid) override {
    BehaviourOutput out = PeakBehaviour::tick(ctx, grid);
    if (ticks == n_) mark_complete();
    return out;
  }

 private:
  int n_;
};

HelmContext context() {
  static const std::vector<Contact> kNoContacts;
  HelmContext ctx;
  ctx.contacts = &kNoContacts;
  return ctx;
}

TEST(Helm, ArgmaxOfTheWeightedSum) {
  Helm helm;
  helm.add(std::make_unique<PeakBehaviour>("east", 90.0, 1.0, 100.0));
  helm.add(std::make_unique<PeakBehaviour>("south", 180.0, 1.0, 300.0));
  const HelmDecision d = helm.tick(context());
  EXPECT_FALSE(d.all_stop);
  EXPECT_TRUE(d.all_stop_reason.empty());
  EXPECT_EQ(d.objectives, 2);
  EXPECT_DOUBLE_EQ(d.course_deg, 180.0);
  EXPECT_DOUBLE_EQ(d.speed_mps, 1.0);
}

TEST(Helm, HeavierWeightWinsEitherWay) {
  Helm helm;
  helm.add(std::make_unique<PeakBehaviour>("east", 90.0, 0.5, 300.0));
  helm.add(std::make_unique<PeakBehaviour>("south", 180.0, 1.5, 100.0));
  const HelmDecision d = helm.tick(context());
  EXPECT_DOUBLE_EQ(d.course_deg, 90.0);
  EXPECT_NEAR(d.speed_mps, 0.5, 1e-12);
  // Between steps, the lighter objective's slope pulls the speed up within the step, never past.
  helm.set_speed_between_steps(true);
  const HelmDecision between = helm.tick(context());
  EXPECT_GT(between.speed_mps, 0.5);
  EXPECT_LT(between.speed_mps, 0.55);
}

TEST(Helm, CoursePeakAcrossNorth) {
  Helm helm;
  helm.add(std::make_unique<PeakBehaviour>("n", 355.0, 1.0, 100.0));
  EXPECT_DOUBLE_EQ(helm.tick(context()).course_deg, 355.0);
}

TEST(Helm, TiesBreakToTheLowestSpeed) {
  Helm helm;
  helm.add(std::make_unique<CellsBehaviour>(
      std::vector<CellsBehaviour::Cell>{{100, 10, 50.0f}, {200, 5, 50.0f}, {300, 15, 50.0f}}));
  const HelmDecision d = helm.tick(context());
  EXPECT_DOUBLE_EQ(d.course_deg, 200.0);
  EXPECT_NEAR(d.speed_mps, 0.5, 1e-12);
}

TEST(Helm, TiesAtOneSpeedBreakToTheLowestCourse) {
  Helm helm;
  helm.add(std::make_unique<CellsBehaviour>(
      std::vector<CellsBehaviour::Cell>{{30, 7, 50.0f}, {20, 7, 50.0f}, {350, 7, 50.0f}}));
  const HelmDecision d = helm.tick(context());
  EXPECT_DOUBLE_EQ(d.course_deg, 20.0);
  EXPECT_NEAR(d.speed_mps, 0.7, 1e-12);
}

TEST(Helm, FlatUtilityGivesCourseZeroSpeedZero) {
  Helm helm;
  helm.add(std::make_unique<CellsBehaviour>(std::vector<CellsBehaviour::Cell>{}, 40.0f));
  const HelmDecision d = helm.tick(context());
  EXPECT_FALSE(d.all_stop);
  EXPECT_DOUBLE_EQ(d.course_deg, 0.0);
  EXPECT_DOUBLE_EQ(d.speed_mps, 0.0);
}

TEST(Helm, NoBehavioursIsAllStop) {
  Helm helm;
  const HelmDecision d = helm.tick(context());
  EXPECT_TRUE(d.all_stop);
  EXPECT_EQ(d.all_stop_reason, "no objective");
  EXPECT_EQ(d.objectives, 0);
  EXPECT_DOUBLE_EQ(d.speed_mps, 0.0);
}

TEST(Helm, NoObjectiveIsAllStop) {
  Helm helm;
  helm.add(std::make_unique<QuietBehaviour>());
  helm.add(std::make_unique<QuietBehaviour>(std::nullopt, true, 0.0));  // weight 0: no say
  const HelmDecision d = helm.tick(context());
  EXPECT_TRUE(d.all_stop);
  EXPECT_EQ(d.all_stop_reason, "no objective");
  EXPECT_EQ(d.objectives, 0);
  EXPECT_DOUBLE_EQ(d.speed_mps, 0.0);
}

TEST(Helm, AllStopReasonStopsTheVehicle) {
  Helm helm;
  helm.add(std::make_unique<PeakBehaviour>("east", 90.0, 1.0, 100.0));
  helm.add(std::make_unique<QuietBehaviour>("outside the operating region"));
  helm.add(std::make_unique<QuietBehaviour>("second reason"));
  const HelmDecision d = helm.tick(context());
  EXPECT_TRUE(d.all_stop);
  EXPECT_EQ(d.all_stop_reason, "outside the operating region");  // the first one
  EXPECT_DOUBLE_EQ(d.speed_mps, 0.0);
}

TEST(Helm, LifeCycleFollowsTheRunCondition) {
  Helm helm;
  bool run = true;
  auto* b = helm.add(std::make_unique<PeakBehaviour>("b", 90.0, 1.0, 100.0));
  b->set_run_condition([&run]() { return run; });
  EXPECT_EQ(b->state(), BehaviourState::kIdle);

  helm.tick(context());
  EXPECT_EQ(b->state(), BehaviourState::kRunning);
  EXPECT_EQ(b->starts, 1);
  EXPECT_EQ(b->ticks_at_last_start, 0);  // on_run_start before the first tick
  EXPECT_EQ(b->ticks, 1);
  helm.tick(context());
  EXPECT_EQ(b->starts, 1);
  EXPECT_EQ(b->ticks, 2);
  EXPECT_EQ(b->idles, 0);

  run = false;
  HelmDecision d = helm.tick(context());
  EXPECT_EQ(b->state(), BehaviourState::kIdle);
  EXPECT_EQ(b->idles, 1);
  EXPECT_EQ(b->ticks, 2);  // not ticked while its condition is false
  EXPECT_TRUE(d.all_stop);
  EXPECT_EQ(d.all_stop_reason, "no objective");
  helm.tick(context());
  EXPECT_EQ(b->idles, 1);  // only on running -> idle

  run = true;
  d = helm.tick(context());
  EXPECT_EQ(b->state(), BehaviourState::kRunning);
  EXPECT_EQ(b->starts, 2);
  EXPECT_EQ(b->ticks_at_last_start, 2);
  EXPECT_EQ(b->ticks, 3);
  EXPECT_FALSE(d.all_stop);
}

TEST(Helm, IdleBehaviourWithFalseConditionGetsNoHooks) {
  Helm helm;
  auto* b = helm.add(std::make_unique<PeakBehaviour>("b", 90.0, 1.0, 100.0));
  b->set_run_condition([]() { return false; });
  helm.tick(context());
  EXPECT_EQ(b->starts, 0);
  EXPECT_EQ(b->idles, 0);
  EXPECT_EQ(b->ticks, 0);
  EXPECT_EQ(b->state(), BehaviourState::kIdle);
}

TEST(Helm, CompletedBehavioursAreSkipped) {
  Helm helm;
  auto* f = helm.add(std::make_unique<FinishingBehaviour>(2));
  auto* other = helm.add(std::make_unique<PeakBehaviour>("other", 270.0, 1.0, 10.0));
  EXPECT_DOUBLE_EQ(helm.tick(context()).course_deg, 45.0);
  EXPECT_DOUBLE_EQ(helm.tick(context()).course_deg, 45.0);  // completes on this tick
  EXPECT_EQ(f->state(), BehaviourState::kComplete);
  const HelmDecision d = helm.tick(context());
  EXPECT_EQ(f->ticks, 2);
  EXPECT_EQ(d.objectives, 1);
  EXPECT_DOUBLE_EQ(d.course_deg, 270.0);
  EXPECT_EQ(other->ticks, 3);

  other->set_state(BehaviourState::kComplete);
  const HelmDecision stop = helm.tick(context());
  EXPECT_EQ(other->ticks, 3);
  EXPECT_EQ(other->idles, 0);
  EXPECT_TRUE(stop.all_stop);
}

TEST(Helm, FindByName) {
  Helm helm;
  auto* a = helm.add(std::make_unique<PeakBehaviour>("a", 0.0, 1.0, 1.0));
  auto* b = helm.add(std::make_unique<PeakBehaviour>("b", 0.0, 1.0, 1.0));
  EXPECT_EQ(helm.find("a"), a);
  EXPECT_EQ(helm.find("b"), b);
  EXPECT_EQ(helm.find("c"), nullptr);
  EXPECT_EQ(helm.behaviours().size(), 2u);
}

TEST(DecisionDomain, SpeedIndexRoundsAndClamps) {
  EXPECT_EQ(speed_index_of(0.0), 0);
  EXPECT_EQ(speed_index_of(0.04), 0);
  EXPECT_EQ(speed_index_of(0.06), 1);
  EXPECT_EQ(speed_index_of(1.24), 12);
  EXPECT_EQ(speed_index_of(1.26), 13);
  EXPECT_EQ(speed_index_of(2.0), 20);
  EXPECT_EQ(speed_index_of(2.04), 20);
  EXPECT_EQ(speed_index_of(5.0), 20);
  EXPECT_EQ(speed_index_of(-1.0), 0);
  EXPECT_EQ(speed_index_of(std::numeric_limits<double>::quiet_NaN()), 0);
  EXPECT_EQ(speed_index_of(std::numeric_limits<double>::infinity()), 0);
  for (int s = 0; s < kSpeedCount; ++s) EXPECT_EQ(speed_index_of(speed_of(s)), s);
}

TEST(DecisionDomain, RefinedSpeedIsTheTentVertex) {
  // A tent of slope 100 per m/s with its top at 1.243 m/s, sampled at 1.1, 1.2 and 1.3.
  const auto tent = [](double v) {
    return static_cast<float>(100.0 - 100.0 * std::abs(v - 1.243));
  };
  EXPECT_NEAR(refined_speed_mps(12, tent(1.1), tent(1.2), tent(1.3)), 1.243, 1e-5);
  const auto low = [](double v) { return static_cast<float>(50.0 - 30.0 * std::abs(v - 0.68)); };
  EXPECT_NEAR(refined_speed_mps(7, low(0.6), low(0.7), low(0.8)), 0.68, 1e-5);
  // Symmetric about the cell: the cell itself.
  EXPECT_DOUBLE_EQ(refined_speed_mps(12, 90.0f, 100.0f, 90.0f), speed_of(12));
  // Never more than half a step off, whatever the utilities.
  EXPECT_NEAR(refined_speed_mps(5, 0.0f, 100.0f, 99.999f), 0.55, 1e-4);
  EXPECT_LE(refined_speed_mps(5, 0.0f, 100.0f, 99.999f), 0.55);
}

TEST(DecisionDomain, RefinedSpeedKeepsTheGridWhereNothingPointsOff) {
  EXPECT_DOUBLE_EQ(refined_speed_mps(0, 0.0f, 100.0f, 90.0f), 0.0);  // a stop stays a stop
  EXPECT_DOUBLE_EQ(refined_speed_mps(kSpeedCount - 1, 90.0f, 100.0f, 0.0f), kMaxSpeedMps);
  EXPECT_DOUBLE_EQ(refined_speed_mps(8, 50.0f, 100.0f, 100.0f), speed_of(8));  // a plateau
  EXPECT_DOUBLE_EQ(refined_speed_mps(8, 100.0f, 100.0f, 50.0f), speed_of(8));
  const float nan = std::numeric_limits<float>::quiet_NaN();
  EXPECT_DOUBLE_EQ(refined_speed_mps(8, nan, 100.0f, 50.0f), speed_of(8));
  EXPECT_DOUBLE_EQ(refined_speed_mps(8, 50.0f, nan, 50.0f), speed_of(8));
}

TEST(Helm, SpeedBetweenGridStepsFromTheUtility) {
  // The convoy law wants 1.243 m/s: between steps the helm gives it, not the grid's 1.2.
  Helm helm;
  helm.add(std::make_unique<PeakBehaviour>("law", 90.0, 1.243, 100.0));
  EXPECT_NEAR(helm.tick(context()).speed_mps, 1.2, 1e-12);
  helm.set_speed_between_steps(true);
  const HelmDecision d = helm.tick(context());
  EXPECT_DOUBLE_EQ(d.course_deg, 90.0);
  EXPECT_NEAR(d.speed_mps, 1.243, 1e-4);
}

TEST(DecisionDomain, CourseIndexRoundsAndWraps) {
  EXPECT_EQ(course_index_of(0.0), 0);
  EXPECT_EQ(course_index_of(45.4), 45);
  EXPECT_EQ(course_index_of(45.6), 46);
  EXPECT_EQ(course_index_of(359.4), 359);
  EXPECT_EQ(course_index_of(359.6), 0);  // rounds to 360 = 0
  EXPECT_EQ(course_index_of(-0.4), 0);
  EXPECT_EQ(course_index_of(-1.0), 359);
  EXPECT_EQ(course_index_of(-90.0), 270);
  EXPECT_EQ(course_index_of(720.2), 0);
  EXPECT_EQ(course_index_of(450.0), 90);
  EXPECT_EQ(course_index_of(std::numeric_limits<double>::quiet_NaN()), 0);
  for (int c = 0; c < kCourseCount; ++c) EXPECT_EQ(course_index_of(course_of(c)), c);
}

TEST(DecisionDomain, CoursePeakValues) {
  const auto u = course_peak({90.0, 10.0, 20.0, 20.0});
  EXPECT_FLOAT_EQ(u[90], 100.0f);
  EXPECT_FLOAT_EQ(u[95], 90.0f);   // half the summit delta
  EXPECT_FLOAT_EQ(u[100], 80.0f);  // summit_delta lost at the peak width
  EXPECT_FLOAT_EQ(u[80], 80.0f);
  EXPECT_FLOAT_EQ(u[105], 60.0f);  // a quarter of the base width: 80 * 0.75
  EXPECT_FLOAT_EQ(u[75], 60.0f);
  EXPECT_FLOAT_EQ(u[110], 40.0f);
  EXPECT_FLOAT_EQ(u[120], 0.0f);  // end of the base
  EXPECT_FLOAT_EQ(u[60], 0.0f);
  EXPECT_FLOAT_EQ(u[270], 0.0f);
}

TEST(DecisionDomain, CoursePeakWrapsAt360) {
  const auto u = course_peak({355.0, 10.0, 20.0, 20.0});
  EXPECT_FLOAT_EQ(u[355], 100.0f);
  EXPECT_FLOAT_EQ(u[0], 90.0f);
  EXPECT_FLOAT_EQ(u[5], 80.0f);
  EXPECT_FLOAT_EQ(u[10], 60.0f);
  EXPECT_FLOAT_EQ(u[345], 80.0f);
  EXPECT_FLOAT_EQ(u[25], 0.0f);
  const auto v = course_peak({0.0, 0.0, 180.0, 0.0});
  EXPECT_FLOAT_EQ(v[0], 100.0f);
  EXPECT_FLOAT_EQ(v[90], 50.0f);
  EXPECT_FLOAT_EQ(v[270], 50.0f);
  EXPECT_FLOAT_EQ(v[180], 0.0f);
  EXPECT_FLOAT_EQ(v[359], v[1]);
}

TEST(DecisionDomain, SpeedPeakValues) {
  const auto u = speed_peak({1.0, 0.2, 0.5, 20.0});
  EXPECT_NEAR(u[10], 100.0f, 1e-4);
  EXPECT_NEAR(u[11], 90.0f, 1e-4);
  EXPECT_NEAR(u[9], 90.0f, 1e-4);
  EXPECT_NEAR(u[12], 80.0f, 1e-4);
  EXPECT_NEAR(u[8], 80.0f, 1e-4);
  EXPECT_NEAR(u[15], 80.0f * (1.0f - 0.3f / 0.5f), 1e-4);
  EXPECT_NEAR(u[18], 0.0f, 1e-4);
  EXPECT_NEAR(u[0], 0.0f, 1e-4);
  EXPECT_NEAR(u[20], 0.0f, 1e-4);
}

TEST(DecisionDomain, SetCoupledNormalisesTheWeights) {
  UtilityGrid g;
  std::array<float, kCourseCount> cu{};
  std::array<float, kSpeedCount> su{};
  cu[10] = 100.0f;
  su[3] = 40.0f;
  g.set_coupled(cu, su, 3.0, 1.0);
  EXPECT_FLOAT_EQ(g.at(10, 3), 0.75f * 100.0f + 0.25f * 40.0f);
  EXPECT_FLOAT_EQ(g.at(10, 4), 75.0f);
  EXPECT_FLOAT_EQ(g.at(11, 3), 10.0f);
  EXPECT_FLOAT_EQ(g.at(11, 4), 0.0f);
  EXPECT_FLOAT_EQ(g.data()[3 * kCourseCount + 10], g.at(10, 3));  // one speed row contiguous
}

}  // namespace
}  // namespace convoy::helm
