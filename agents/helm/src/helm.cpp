#include "convoy/helm/helm.h"

#include <algorithm>

namespace convoy::helm {

const char* to_string(BehaviourState state) {
  switch (state) {
    case BehaviourState::kIdle: return "idle";
    case BehaviourState::kRunning: return "running";
    case BehaviourState::kComplete: return "complete";
  }
  return "unknown";
}

Behaviour* Helm::find(const std::string& name) const {
  for (const auto& b : behaviours_) {
    if (b->name() == name) return b.get();
  }
  return nullptr;
}

HelmDecision Helm::tick(const HelmContext& ctx) {
  HelmDecision decision;
  std::fill(total_.begin(), total_.end(), 0.0f);
  for (const auto& b : behaviours_) {
    if (b->state() == BehaviourState::kComplete) continue;
    const bool run = b->run_condition_holds();
    if (!run) {
      if (b->state() == BehaviourState::kRunning) {
        b->set_state(BehaviourState::kIdle);
        b->on_idle();
      }
      continue;
    }
    if (b->state() == BehaviourState::kIdle) {
      b->set_state(BehaviourState::kRunning);
      b->on_run_start();
    }
    const BehaviourOutput out = b->tick(ctx, scratch_);
    if (out.all_stop_reason && !decision.all_stop) {
      decision.all_stop = true;
      decision.all_stop_reason = *out.all_stop_reason;
    }
    if (!out.has_objective || out.priority_weight <= 0.0) continue;
    ++decision.objectives;
    const float w = static_cast<float>(out.priority_weight);
    const float* src = scratch_.data();
    for (std::size_t i = 0; i < kCellCount; ++i) total_[i] += w * src[i];
  }
  if (decision.all_stop) return decision;
  if (decision.objectives == 0) {
    decision.all_stop = true;
    decision.all_stop_reason = "no objective";
    return decision;
  }
  // Strict > keeps the first maximum: lowest speed row, then lowest course.
  std::size_t best = 0;
  for (std::size_t i = 1; i < kCellCount; ++i) {
    if (total_[i] > total_[best]) best = i;
  }
  const int course = static_cast<int>(best % kCourseCount);
  const int speed = static_cast<int>(best / kCourseCount);
  decision.course_deg = course_of(course);
  const auto cell = [&](int s) {
    return s >= 0 && s < kSpeedCount ? total_[static_cast<std::size_t>(s * kCourseCount + course)]
                                     : 0.0f;
  };
  decision.speed_mps = speed_between_steps_
                           ? refined_speed_mps(speed, cell(speed - 1), cell(speed), cell(speed + 1))
                           : speed_of(speed);
  return decision;
}

}  // namespace convoy::helm
