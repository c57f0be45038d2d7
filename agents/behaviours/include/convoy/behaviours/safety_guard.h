#pragma once
// Safety guard: the last word on the helm's decision. The helm weighs collision avoidance
// against the convoy and waypoint objectives, so a vehicle keen to catch up can still choose a
// course and speed that runs it into another hull (seen in crowded starts: two joiners merging
// side by side at 1.4 m/s). The guard predicts each contact's separation over a short horizon
// and keeps the decision if it stays clear; otherwise it slows down on the helm's course, and
// if that leaves no more than a creep, it turns to the clear course nearest the helm's.
//
// Prediction: own heading turns the short way to the candidate course at a rate set by the
// speed and own speed moves to the candidate speed with a first-order lag; contacts run
// straight, dead-reckoned from their reports (never backwards); unseen ones stay put.

#include <string>
#include <vector>

#include "convoy/helm/behaviour.h"

namespace convoy::behaviours {

struct SafetyGuardParams {
  bool enabled = true;
  /// A candidate is clear when no contact comes closer than this within horizon_s. For a
  /// contact already closer it is clear when it comes no closer still. For a contact within
  /// escape_range_m it is also clear when it stays at least escape_distance_m off and ends the
  /// horizon farther off than now: turning away from a hull close ahead takes the bow past it
  /// first. Between clear_distance_m and escape_range_m that floor rises linearly to
  /// clear_distance_m (with the escape only inside clear_distance_m, a hull held at 2.07 m,
  /// just outside, could move nowhere and stayed boxed in for good).
  ///
  /// An unseen contact (helm::Contact::unseen: where a silent hull may have stopped) will not
  /// move out of the way, and a hull stopped 2 m short of it with the bow on it, turning only
  /// under way, would be boxed in for good. So for it, instead of ending farther off, a
  /// candidate must end where a tightest turn at creep_speed_mps, one way or the other, takes
  /// it half round keeping every unseen contact as far off as the rule it passed asks.
  double clear_distance_m = 2.0;
  double escape_distance_m = 1.3;
  double escape_range_m = 3.0;
  double horizon_s = 8.0;
  double step_s = 0.25;  ///< prediction step
  /// Own speed in the prediction moves from the current speed to the candidate one with this
  /// time constant (the Heron coasting down: mass / linear surge damping = 1.3 s).
  double speed_time_constant_s = 1.3;
  /// Own turn in the prediction: at speed u the tightest circle has radius min_turn_radius_m +
  /// turn_radius_per_speed_s * u (the hull at full mix: 4.2 m across at 0.17 m/s, 12 m at
  /// 1.1 m/s, hull_report), at most max_turn_rate_degps. A hull that has all but stopped
  /// hardly turns: that is what lets one creep into a hull it means to turn away from.
  double min_turn_radius_m = 2.1;
  double turn_radius_per_speed_s = 4.0;
  double max_turn_rate_degps = 12.0;
  /// The turn rate moves from the present yaw rate to the one wanted with this time constant
  /// (heading loop and yaw inertia: a full turn ordered at 0.9 m/s averages 4 deg/s over its
  /// first 0.6 s and 9 deg/s after). Slowing down, the rate is the one for the lower speed:
  /// the thrust, and with it the rudder, is the one for that speed.
  double turn_time_constant_s = 0.5;
  double speed_step_mps = 0.1;  ///< candidate speeds on the helm's course: down by this
  /// Slowed to this or less on the helm's course (and the helm wants more), the guard looks
  /// for another course, at this speed or more: waiting there could last for ever, as the
  /// helm keeps asking for it.
  double creep_speed_mps = 0.2;
  double course_step_deg = 5.0;    ///< other courses are tried this far apart, nearest first
  double contact_timeout_s = 5.0;  ///< contacts with older reports are not predicted
  /// Last resort, boxed in at a standstill (at most pivot_max_speed_mps) with nothing but a
  /// stop clear while the helm wants to move: a pivot on the spot (frontseat set_pivot) to the
  /// nearest course clear at a creep (waiting for a hull holding at its home would last for
  /// ever; a returning vehicle was held 6.9 m from its own home that way). In the
  /// prediction the heading moves towards the course at pivot_rate_degps with this time
  /// constant (the Heron at 25 / 40 % thrust: 16 deg in 2 s, 34 in 3 s, 82 in 5 s), to within
  /// pivot_done_deg (the agent sets it from frontseat.pivot_done_deg), and the hull stays put.
  bool pivot = true;
  double pivot_rate_degps = 30.0;
  double pivot_time_constant_s = 2.5;
  double pivot_max_speed_mps = 0.15;
  double pivot_done_deg = 10.0;
  void validate(const std::string& prefix = "safety_guard") const;  ///< ConfigError
};

struct GuardResult {
  double course_deg = 0.0;
  /// Never above the helm's, but for a creep when the helm's speed is not clear and a turn at
  /// creep_speed_mps is.
  double speed_mps = 0.0;
  bool slowed = false;  ///< speed below the helm's
  bool turned = false;  ///< course other than the helm's
  /// Closest predicted approach for the result; +inf with no contact in reach.
  double predicted_min_separation_m = 0.0;
  bool pivot = false;  ///< turn on the spot to course_deg first
};

/// Pure: the same inputs give the same result. A contact with a non-finite field, a negative
/// speed or a report older than contact_timeout_s is skipped; non-finite own nav or decision
/// leaves the decision as it is. When nothing is clear, the candidate tried with the largest
/// predicted separation is returned (the helm's course and the lowest speed of equals).
GuardResult guard_motion(const SafetyGuardParams& params, double now_s, const helm::OwnNav& nav,
                         double course_deg, double speed_mps,
                         const std::vector<helm::Contact>& contacts);

}  // namespace convoy::behaviours
