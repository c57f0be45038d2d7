#pragma once
// The frontseat chain between the helm and the thrusters, with the semantics of the paper's
// pMarinePID + im300 (convoy-facts section 7):
//
//   rudder  = PID_heading(wrap180(desired - crab - current heading)), clipped to +-max_rudder_deg
//             (crab: the measured drift angle, CrabEstimator, 0 unless crab is configured;
//             the helm's heading is then a course over ground)
//             (with heading_derivative_on_measurement, kd acts on -d(heading)/dt instead)
//   thrust  = speed x speed_factor                       (SpeedMode::kSpeedFactor), or
//             last thrust + PID_speed(desired - current)  (SpeedMode::kIncrementalPid)
//             clipped to [0, max_thrust_pct]
//   mix     = rudder / full_mix_rudder_deg, clipped to [-1, 1]
//   zeta_LR = mixer of Eq. 10
//
// Zero thrust (and so zero rudder) when the desired speed is below min_speed_mps, and when the
// helm's or the navigation's last input is older than stale_timeout_s or has never arrived.
// All times are sim seconds supplied by the caller; the incremental speed gains act per call,
// as in MOOS, so call update() at the configured control period.

#include "convoy/frontseat/crab_estimator.h"
#include "convoy/frontseat/scalar_pid.h"
#include "convoy/frontseat/thrust_mixer.h"

#include <string_view>

#include "convoy/common/param_fields.h"

namespace convoy::frontseat {

enum class SpeedMode { kIncrementalPid, kSpeedFactor };

/// The thrust that holds a speed u on the M300, about base + per_mps x u
/// (FrontseatParams::brake_*).
inline constexpr double kM300BrakeBasePct = 13.0;
inline constexpr double kM300BrakePctPerMps = 26.0;
const char* to_string(SpeedMode mode);  ///< "incremental_pid", "speed_factor"
/// Sets `out` to the mode named by to_string(); false if there is none.
bool from_string(std::string_view text, SpeedMode& out);

struct FrontseatParams {
  // M300 gains from the authors' missions.
  PidGains heading_pid{.kp = 0.9,
                       .ki = 0.3,
                       .kd = 0.6,
                       .integral_limit = 0.3,
                       .output_limit = 100.0,
                       .max_gap_s = 1.0};
  PidGains speed_pid{.kp = 1.0,
                     .ki = 0.0,
                     .kd = 0.0,
                     .integral_limit = 0.07,
                     .output_limit = 100.0,
                     .max_gap_s = 1.0};
  SpeedMode speed_mode = SpeedMode::kIncrementalPid;
  double speed_factor_pct_per_mps = 20.0;  ///< only for kSpeedFactor
  double max_rudder_deg = 100.0;           ///< pMarinePID's rudder clip
  double full_mix_rudder_deg = 30.0;       ///< im300: this rudder gives mix 1
  /// Take the heading derivative on the measured heading (minus its rate) rather than on the
  /// error: the helm's course moves in 1 deg steps, and each step otherwise gives a
  /// derivative kick that the hull answers with a wiggle. false = pMarinePID's behaviour.
  bool heading_derivative_on_measurement = false;
  double max_thrust_pct = 100.0;
  double min_speed_mps = 0.001;  ///< desired speeds below this mean all stop
  /// Pivot (set_pivot): the Heron turns on the spot with one thruster ahead at
  /// pivot_forward_pct and the other astern at pivot_reverse_pct (these two balance the
  /// M300's forward and reverse force curves: 25 / 40 % turn it 90 deg in 5 s, moving it
  /// 1 cm), until the heading is within pivot_done_deg of the helm's. The paper's mixer
  /// never reverses; this is only for a hull boxed in at a standstill (the safety guard's
  /// last resort). pivot_reverse_pct = 0: no pivot.
  double pivot_forward_pct = 25.0;
  double pivot_reverse_pct = 40.0;
  double pivot_done_deg = 10.0;
  /// Braking (set_brake: the agent's while the safety guard lowers the helm's speed): the
  /// thrust is at most brake_base_pct + brake_pct_per_mps x desired speed, the thrust that
  /// holds that speed on the M300 (force table and damping: 21 % at 0.3 m/s, 29 % at 0.6, 44 %
  /// at 1.2), so that the hull coasts down to it as the guard predicts. The incremental loop
  /// alone lowers thrust by kp x error per step, 7 %/s for 0.7 m/s too fast: a hull the guard
  /// had slowed to 0.4 m/s ran on at 1.3 m/s for 3 s into another. Both 0 (the default): no
  /// braking; the M300's values are kM300BrakeBasePct and kM300BrakePctPerMps.
  double brake_base_pct = 0.0;
  double brake_pct_per_mps = 0.0;
  /// Crab-angle compensation (CrabEstimator, fed by set_nav(const NavState&)): off by default.
  CrabParams crab;
  double stale_timeout_s = 2.0;
  double control_period_s = 0.1;  ///< the rate update() is meant to be called at

  template <class S, class V>
  static void fields(S& s, V&& v) {
    v("heading_pid", s.heading_pid);
    v("speed_pid", s.speed_pid);
    v("speed_mode", s.speed_mode);
    v("speed_factor_pct_per_mps", s.speed_factor_pct_per_mps, non_negative());
    v("max_rudder_deg", s.max_rudder_deg, positive());
    v("full_mix_rudder_deg", s.full_mix_rudder_deg, positive());
    v("heading_derivative_on_measurement", s.heading_derivative_on_measurement);
    v("max_thrust_pct", s.max_thrust_pct, in_range(0.0, 100.0));
    v("min_speed_mps", s.min_speed_mps, non_negative());
    v("pivot_forward_pct", s.pivot_forward_pct, in_range(0.0, 100.0));
    v("pivot_reverse_pct", s.pivot_reverse_pct, in_range(0.0, 100.0));
    v("pivot_done_deg", s.pivot_done_deg, in_range(1.0, 90.0));
    v("brake_base_pct", s.brake_base_pct, in_range(0.0, 100.0));
    v("brake_pct_per_mps", s.brake_pct_per_mps, non_negative());
    v("crab", s.crab);
    v("stale_timeout_s", s.stale_timeout_s, positive());
    v("control_period_s", s.control_period_s, positive());
  }
  /// Throws convoy::ConfigError naming frontseat.<field> and the value.
  void validate() const;
};

/// Why the last update() produced zero thrust, if it did.
enum class FrontseatStatus { kActive, kNoHelm, kNoNav, kStaleHelm, kStaleNav, kZeroSpeed };

struct FrontseatOutput {
  double thrust_pct = 0.0;  ///< zeta_d
  double rudder_deg = 0.0;
  double mix = 0.0;  ///< m in [-1, 1]
  ThrusterPair thrusters;
  FrontseatStatus status = FrontseatStatus::kNoHelm;
  double crab_deg = 0.0;  ///< the crab angle allowed for (0 when off)
};

class Frontseat {
 public:
  explicit Frontseat(const FrontseatParams& params);  ///< validates params

  void set_helm(double desired_heading_deg, double desired_speed_mps, double stamp_s);
  void set_nav(double heading_deg, double speed_mps, double stamp_s);
  /// As above, and the fix (position, yaw rate) also feeds the crab estimate.
  void set_nav(const NavState& nav);
  /// While on, update() turns the hull on the spot towards the helm's heading (whatever the
  /// helm's speed) until within pivot_done_deg, then drives as usual.
  void set_pivot(bool on) { pivot_ = on; }
  /// While on, the thrust is capped as FrontseatParams::brake_* say (incremental mode).
  void set_brake(bool on) { brake_ = on; }

  /// One control step at now_s.
  FrontseatOutput update(double now_s);

  const FrontseatParams& params() const { return params_; }
  const CrabEstimator& crab() const { return crab_; }

 private:
  FrontseatOutput stop(FrontseatStatus status);

  FrontseatParams params_;
  ScalarPid heading_pid_;
  ScalarPid speed_pid_;
  CrabEstimator crab_;
  bool have_helm_ = false;
  bool have_nav_ = false;
  double desired_heading_deg_ = 0.0;
  double desired_speed_mps_ = 0.0;
  double helm_stamp_s_ = 0.0;
  double heading_deg_ = 0.0;
  double speed_mps_ = 0.0;
  double nav_stamp_s_ = 0.0;
  double heading_unwrapped_deg_ = 0.0;  ///< the measured heading, continuous across 0/360
  double thrust_pct_ = 0.0;
  bool pivot_ = false;
  bool brake_ = false;
};

const char* to_string(FrontseatStatus status);

}  // namespace convoy::frontseat
