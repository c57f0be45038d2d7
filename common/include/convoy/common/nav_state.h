#pragma once
// A vehicle's own navigation, sim-time stamped: what its hull's navigation (the vehicle bus)
// gives its autonomy, and what the helm reads. Plain data, shared by both sides of the bus.

namespace convoy {

struct NavState {
  double x_m = 0.0;  ///< east
  double y_m = 0.0;  ///< north
  double heading_deg = 0.0;
  double speed_mps = 0.0;  ///< over ground
  double yaw_rate_degps = 0.0;
  double stamp_s = 0.0;
};

}  // namespace convoy
