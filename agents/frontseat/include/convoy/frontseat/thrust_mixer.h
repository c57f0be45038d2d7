#pragma once
// The im300 mixer of paper Eq. 10: zeta_{L,R} = zeta_d +- 0.5 * zeta_d * m, clipped to
// [0, 100] (the Heron's default mixer never reverses). m in [-1, 1]; m > 0 turns to starboard
// (more left thrust). A non-finite input gives zero thrust on both sides.

namespace convoy::frontseat {

struct ThrusterPair {
  double left_pct = 0.0;
  double right_pct = 0.0;
};

/// thrust_pct is clipped to [0, 100] and mix to [-1, 1] before mixing.
ThrusterPair mix_thrust(double thrust_pct, double mix);

}  // namespace convoy::frontseat
