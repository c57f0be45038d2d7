#pragma once
// 3-DoF Heron M300 hull (paper Eq. 7-11) integrated with fixed-step RK4.
//
//   H * dv/dt = tau(zeta_L, zeta_R) + tau_wind - C(v) v - D(v) v        (Eq. 7, 9, 11)
//   dx/dt     = R(psi) v + current                                       (Eq. 8)
//   dzeta/dt  = (zeta_cmd - zeta) / thruster_lag                         (actuator lag)
//
// State: world pose (x east, y north, psi compass heading in rad, clockwise from north), body
// velocities through the water (u forward, v starboard, r yaw rate; r > 0 turns to starboard)
// and the two thrusters' actual inputs in percent. The model is pure and const: a function of
// (state, command, environment, params).

#include <Eigen/Core>

#include "convoy/hull/environment.h"
#include "convoy/hull/heron_params.h"
#include "convoy/hull/thrust_model.h"

namespace convoy::hull {

struct HullState {
  double x_m = 0.0;             ///< east
  double y_m = 0.0;             ///< north
  double psi_rad = 0.0;         ///< compass heading, wrapped to [0, 2 pi) after each step
  double u_mps = 0.0;           ///< surge through the water
  double v_mps = 0.0;           ///< sway through the water (starboard positive)
  double r_radps = 0.0;         ///< yaw rate
  double zeta_left_pct = 0.0;   ///< left thruster input actually applied (after lag)
  double zeta_right_pct = 0.0;  ///< right thruster input actually applied (after lag)
};

/// Thruster inputs in percent. Clamped by the model to [0, 100], or [-100, 100] with reverse;
/// a non-finite input is treated as 0 (fail safe).
struct ThrusterCommand {
  double left_pct = 0.0;
  double right_pct = 0.0;
};

/// Time derivative of HullState, in the same order.
using StateVector = Eigen::Matrix<double, 8, 1>;

/// Ground-referenced quantities a navigation sensor reports.
struct HullKinematics {
  double heading_deg = 0.0;  ///< [0, 360)
  double speed_over_ground_mps = 0.0;
  double course_over_ground_deg = 0.0;
  double yaw_rate_degps = 0.0;
};

class HeronHull {
 public:
  /// Validates params (throws convoy::ConfigError).
  explicit HeronHull(const HeronParams& params);

  /// Time derivative of the state for a command held over the step and a fixed environment.
  StateVector derivative(const HullState& state, const ThrusterCommand& command,
                         const EnvironmentSample& env) const;

  /// One RK4 step of dt_s. dt_s must be > 0.
  HullState step(const HullState& state, const ThrusterCommand& command,
                 const EnvironmentSample& env, double dt_s) const;

  /// Body forces (surge N, sway N, yaw N m) of the thrusters at their actual inputs.
  Eigen::Vector3d thrust_forces(double zeta_left_pct, double zeta_right_pct) const;

  /// Command clamped to the allowed input range (non-finite -> 0).
  ThrusterCommand clamp_command(const ThrusterCommand& command) const;

  /// Steady surge speed through the water for equal inputs: the root of thrust = drag.
  double steady_surge_speed_mps(double zeta_pct) const;

  HullKinematics kinematics(const HullState& state, const EnvironmentSample& env) const;

  const HeronParams& params() const { return params_; }

 private:
  HeronParams params_;
  ThrustCurve forward_;
  ThrustCurve reverse_;
};

StateVector to_vector(const HullState& s);
HullState from_vector(const StateVector& v);

}  // namespace convoy::hull
