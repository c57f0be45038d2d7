#pragma once
// The Dubins-turn bid of convoy formation (paper Fig. 3, convoy-facts section 3): the length
// of a turn-then-straight path from a vehicle's pose to a target point, which charges for
// turning round, unlike the Euclidean distance.
//
// A turn circle of radius R is placed beside the vehicle on the target's side. While the target
// lies inside that circle the vehicle first runs straight ahead in 0.5 m steps (moving the
// circle with it). It then walks round the circle in 5 deg steps until the straight line to
// the target no longer cuts the circle (at most 1000 steps). The bid is the straight run plus
// the arc plus the final straight distance to the target.

namespace convoy::auction {

struct DubinsBid {
  double cost_m = 0.0;
  double straight_lead_m = 0.0;  ///< straight run before the turn
  double arc_m = 0.0;
  double final_m = 0.0;
};

/// The bid from (x, y, heading_deg) to (target_x, target_y) with turn radius turn_radius_m.
DubinsBid dubins_bid(double x_m, double y_m, double heading_deg, double target_x_m,
                     double target_y_m, double turn_radius_m);

}  // namespace convoy::auction
