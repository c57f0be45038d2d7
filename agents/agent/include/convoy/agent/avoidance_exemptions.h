#pragma once
// Which contacts a vehicle's collision avoidance leaves alone, so that it does not fight the
// convoy's own spacing: the convoy law keeps it off its target, the vehicle behind keeps off
// it, and the safety guard keeps clear of every contact whatever this list says. Pure code.

#include <map>
#include <string>
#include <vector>

#include "convoy/helm/behaviour.h"

namespace convoy::agent {

/// Within this of our heading, and of dead ahead or dead astern, a chain member is in line.
inline constexpr double kColumnHeadingDeg = 45.0;
inline constexpr double kColumnBearingDeg = 45.0;

struct ExemptionContext {
  double x_m = 0.0;  ///< own position and heading
  double y_m = 0.0;
  double heading_deg = 0.0;
  std::vector<std::string> chain;  ///< the convoy's chain as this vehicle knows it, leader first
  std::string self;
  std::string target;    ///< empty: none
  std::string follower;  ///< empty: none
  /// Leading, or a follower that has reached its target's trail.
  bool on_trail = false;
  double min_range_m = 0.0;  ///< nobody this close is left alone, target apart
  bool leave_column = true;  ///< CollisionAvoidanceParams::leave_column_to_convoy
};

/// The names to leave alone:
/// - the target, wherever it is;
/// - the follower, while more than 90 deg off the bow and farther than min_range_m;
/// - with leave_column, once on_trail: any other chain member farther than min_range_m that is
///   in line in chain order, its heading within kColumnHeadingDeg of ours and either ahead of us
///   in the chain and within kColumnBearingDeg of dead ahead, or behind us in the chain and
///   within it of dead astern. In a column closed up by a stop, those two places ahead and
///   behind come within 8-10 m, and avoiding them swerved every other vehicle
///   (docs/autonomy.md, the head-disturbance test).
/// Contacts with a non-finite position or heading are never left alone (the target apart);
/// nobody is left alone for a chain position when this vehicle is not in the chain.
std::vector<std::string> avoidance_exemptions(const ExemptionContext& ctx,
                                              const std::map<std::string, helm::Contact>& contacts);

}  // namespace convoy::agent
