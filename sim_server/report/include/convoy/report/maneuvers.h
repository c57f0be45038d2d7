#pragma once
// Standard manoeuvres that characterise the hull and its frontseat chain, used by the hull
// report and its tests: surge step response, turning circle at a fixed mix, and a heading step
// under the heading PID. Pure functions of the model and parameters; deterministic.

#include <vector>

#include "convoy/frontseat/frontseat.h"
#include "convoy/hull/heron_hull.h"

namespace convoy::report {

/// One row of a manoeuvre's time series.
struct Sample {
  double t_s = 0.0;
  double x_m = 0.0;
  double y_m = 0.0;
  double heading_deg = 0.0;
  double u_mps = 0.0;
  double v_mps = 0.0;
  double r_degps = 0.0;
  double zeta_left_pct = 0.0;
  double zeta_right_pct = 0.0;
  double desired_heading_deg = 0.0;
};

struct SurgeStep {
  double top_speed_mps = 0.0;    ///< surge after duration_s at the input (steady by then)
  double time_to_90pct_s = 0.0;  ///< first time surge >= 0.9 x top speed
  std::vector<Sample> samples;
};

/// Both thrusters stepped from rest to zeta_pct at t = 0.
SurgeStep surge_step(const hull::HeronHull& hull, double zeta_pct, double dt_s, double duration_s);

struct TurningCircle {
  double diameter_m = 0.0;        ///< mean of east and north extents over the last full turn
  double steady_speed_mps = 0.0;  ///< speed over ground in the steady turn
  double steady_yaw_rate_degps = 0.0;
  std::vector<Sample> samples;
};

/// Eq. 10 mix held from rest with thrust zeta_d and mix m until the turn is steady.
TurningCircle turning_circle(const hull::HeronHull& hull, double thrust_pct, double mix,
                             double dt_s, double duration_s);

struct HeadingStep {
  double step_deg = 0.0;
  double overshoot_deg = 0.0;    ///< furthest past the target, in the step's direction
  double rise_time_s = 0.0;      ///< from 10 % to 90 % of the step
  double settling_time_s = 0.0;  ///< after which |error| stays within band_deg
  double band_deg = 0.0;
  bool settled = false;
  std::vector<Sample> samples;
};

/// Cruises at speed_mps on heading 0 under the frontseat for warmup_s, then steps the desired
/// heading by step_deg and runs for duration_s more.
HeadingStep heading_step(const hull::HeronHull& hull, const frontseat::FrontseatParams& params,
                         double speed_mps, double step_deg, double band_deg, double dt_s,
                         double warmup_s, double duration_s);

}  // namespace convoy::report
