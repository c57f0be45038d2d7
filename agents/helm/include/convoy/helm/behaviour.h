#pragma once
// A helm behaviour (MOOS-IvP style): it never commands actuators; each tick it may return a
// utility over the decision domain with a priority weight. The helm owns the weighting and
// the argmax. Behaviours have life-cycle states and a run condition; the helm calls
// on_run_start() on idle -> running and on_idle() on running -> idle, so behaviours reset
// their transient state there.

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "convoy/common/nav_state.h"
#include "convoy/helm/decision_domain.h"

namespace convoy::helm {

/// Own navigation as the helm sees it (sim-time stamped): the vehicle bus's navigation.
using OwnNav = convoy::NavState;

/// Another vehicle, from its node reports.
struct Contact {
  std::string name;
  double x_m = 0.0;
  double y_m = 0.0;
  double heading_deg = 0.0;
  double speed_mps = 0.0;
  double stamp_s = 0.0;
  /// Turn rate (deg/s, clockwise positive) from its last two reports; 0 when not known.
  double turn_rate_degps = 0.0;
  /// Not a report but where a hull gone silent may have stopped: it will not move out of
  /// anyone's way (the safety guard keeps room to turn away from it).
  bool unseen = false;
  /// Behind this vehicle in the convoy's chain: it gives way (keeps clear), this one stands
  /// on (the safety guard keeps less room from it).
  bool gives_way = false;
};

/// Everything a behaviour may read on one tick.
struct HelmContext {
  double time_s = 0.0;
  OwnNav nav;
  const std::vector<Contact>* contacts = nullptr;  ///< never null when the helm runs
};

enum class BehaviourState { kIdle, kRunning, kComplete };
const char* to_string(BehaviourState state);

/// What a behaviour produced this tick.
struct BehaviourOutput {
  bool has_objective = false;  ///< false: nothing to say this tick
  double priority_weight = 0.0;
  /// Set by guardrails that demand the vehicle stop (e.g. outside the operating region).
  std::optional<std::string> all_stop_reason;
};

class Behaviour {
 public:
  explicit Behaviour(std::string name) : name_(std::move(name)) {}
  virtual ~Behaviour() = default;
  Behaviour(const Behaviour&) = delete;
  Behaviour& operator=(const Behaviour&) = delete;

  const std::string& name() const { return name_; }
  BehaviourState state() const { return state_; }

  /// Run condition: the behaviour runs on ticks where this returns true (default: always).
  void set_run_condition(std::function<bool()> condition) { condition_ = std::move(condition); }
  bool run_condition_holds() const { return !condition_ || condition_(); }

  /// Called by the helm on every tick while running. Writes `grid` only when it returns an
  /// output with has_objective.
  virtual BehaviourOutput tick(const HelmContext& ctx, UtilityGrid& grid) = 0;

  /// Life-cycle hooks.
  virtual void on_run_start() {}
  virtual void on_idle() {}

  /// Called by the helm; public so that tests can drive the life cycle.
  void set_state(BehaviourState state) { state_ = state; }

 protected:
  /// A behaviour that finished its job (e.g. last waypoint of the last lap) marks itself.
  void mark_complete() { state_ = BehaviourState::kComplete; }

 private:
  std::string name_;
  BehaviourState state_ = BehaviourState::kIdle;
  std::function<bool()> condition_;
};

}  // namespace convoy::helm
