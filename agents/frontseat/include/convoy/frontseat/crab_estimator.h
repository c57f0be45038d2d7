#pragma once
// The hull's drift, measured, and the crab angle it asks for on a given course. Wind on the
// topsides pushes the M300 sideways (0.3 m/s, 15-25 deg of crab at 1.2 m/s in 6 m/s of cross
// wind); a frontseat that steers the helm's course as a heading then runs every leg beside the
// line its helm aimed along (a pursuit of a point 12 m ahead settles 12 tan(beta) ~ 4 m
// downwind of the trail, and swings across it after each turn).
//
// Model: the sideways (sway) velocity over ground is the projection of one world-frame drift
// vector D on the hull's starboard axis s(psi): v = D . s(psi). Wind from a steady direction
// pushes every heading downwind, so D learnt on one leg also says what the next leg, on
// another heading, will drift: a crab angle held from the last leg would be wrong after every
// turn. Each fix measures v from the displacement since the previous fix and moves D along
// s(psi) by (dt / time_constant_s) x (v - D . s): a least-mean-squares step that learns the
// component the current heading can see. The crab for a course chi at speed U is
// beta = atan2(D . s(chi), U), clamped to +-max_crab_deg: steer heading chi - beta and the
// track lies along chi.
//
// Learning only on a steady track: speed over ground >= min_speed_mps, |yaw rate| <=
// max_yaw_rate_degps and a heading change over the step within max(1 deg, that rate x dt) (a
// turning hull skids, which is not drift). Fixes that do not advance in
// time or move less than min_step_m are skipped (the angle of a tiny step is noise); |D| is
// capped at max_drift_mps. time_constant_s = 0 turns it off (crab 0): pMarinePID's behaviour.
//
// A drift under min_drift_mps is not allowed for, and one over full_drift_mps wholly, with a
// linear ramp between: in calm water the estimate picks up the skid out of slow turns (up to
// 0.07 m/s, 3.5 deg), which is not drift, and steering against it only perturbs the convoy
// (a leader's partition over DDS healed in 11-12 s without, up to 90 s with it). 6 m/s of wind
// gives 0.3 m/s.

#include "convoy/common/nav_state.h"
#include "convoy/common/param_fields.h"

namespace convoy::frontseat {

struct CrabParams {
  double time_constant_s = 0.0;  ///< 0: off
  double max_crab_deg = 30.0;
  double max_drift_mps = 1.0;
  double min_drift_mps = 0.1;    ///< below: no crab
  double full_drift_mps = 0.15;  ///< above: the whole crab
  double min_speed_mps = 0.4;
  double max_yaw_rate_degps = 3.0;
  double min_step_m = 0.02;

  template <class S, class V>
  static void fields(S& s, V&& v) {
    v("time_constant_s", s.time_constant_s, non_negative());
    v("max_crab_deg", s.max_crab_deg, in_range(0.0, 60.0));
    v("max_drift_mps", s.max_drift_mps, non_negative());
    v("min_drift_mps", s.min_drift_mps, non_negative());
    v("full_drift_mps", s.full_drift_mps, non_negative());
    v("min_speed_mps", s.min_speed_mps, positive());
    v("max_yaw_rate_degps", s.max_yaw_rate_degps, positive());
    v("min_step_m", s.min_step_m, positive());
  }
  /// Throws convoy::ConfigError naming prefix.<field> and the value (also when full_drift_mps
  /// is not above min_drift_mps).
  void validate(const char* prefix) const;
};

class CrabEstimator {
 public:
  explicit CrabEstimator(const CrabParams& params);  ///< validates params

  /// One navigation fix; one with a non-finite field is ignored (the estimate holds).
  void update(const NavState& nav);
  /// The crab angle for a track along course_deg at speed_mps (floored at min_speed_mps), deg:
  /// > 0 when the track lies to starboard of the bow. 0 when off or nothing learnt yet.
  double crab_deg(double course_deg, double speed_mps) const;
  double drift_east_mps() const { return drift_east_mps_; }
  double drift_north_mps() const { return drift_north_mps_; }
  bool enabled() const { return params_.time_constant_s > 0.0; }

 private:
  CrabParams params_;
  bool have_fix_ = false;
  NavState last_;
  double drift_east_mps_ = 0.0;
  double drift_north_mps_ = 0.0;
};

}  // namespace convoy::frontseat
