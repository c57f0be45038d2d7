#pragma once
// Safety guard: the last word on the helm's decision. The helm weighs collision avoidance
// against the convoy and waypoint objectives, so a vehicle keen to catch up can still choose a
// course and speed that runs it into another hull (seen in crowded starts: two joiners merging
// side by side at 1.4 m/s). The guard predicts each contact's separation over a short horizon
// and keeps the decision if it stays clear; otherwise it slows down on the helm's course, and
// if that leaves no more than a creep, it turns to the clear course nearest the helm's.
//
// Prediction: own heading turns the short way to the candidate course at a rate set by the
// speed and own speed moves to the candidate speed with a first-order lag; contacts run on from
// their reports (never backwards) at their speed, straight or, with contact_turn_time_constant_s
// > 0, turning at the rate their last two reports showed, a rate that dies away (a joiner
// swinging onto the trail straightens out: dead-reckoned straight, two hulls turning towards
// each other both looked clear until they touched); unseen ones stay put.

#include <string>
#include <vector>

#include "convoy/behaviours/params.h"
#include "convoy/helm/behaviour.h"

namespace convoy::behaviours {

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
  /// The helm's course and speed were not clear for a hull heard, not only for where a silent
  /// one may have stopped (the agent brakes only for the former: braking for every possible
  /// stop of a target whose reports come late cost a lossy convoy its speed).
  bool heard_in_way = false;
};

/// A contact's turn rate from its previous report and a new one: the heading change over the
/// time between them, clamped to max_contact_turn_rate_degps; 0 for a first report (no name),
/// an unseen one, reports out of order or further apart than contact_turn_max_gap_s.
double contact_turn_rate_degps(const SafetyGuardParams& params, const helm::Contact& previous,
                               double heading_deg, double stamp_s);

/// Pure: the same inputs give the same result. A contact with a non-finite field, a negative
/// speed or a report older than contact_timeout_s is skipped; non-finite own nav or decision
/// leaves the decision as it is. When nothing is clear, the candidate tried with the largest
/// predicted separation is returned (the helm's course and the lowest speed of equals).
GuardResult guard_motion(const SafetyGuardParams& params, double now_s, const helm::OwnNav& nav,
                         double course_deg, double speed_mps,
                         const std::vector<helm::Contact>& contacts);

}  // namespace convoy::behaviours
