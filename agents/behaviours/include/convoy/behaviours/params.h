#pragma once
// Parameter structs of the helm behaviours. Defaults at the declaration, unit in each name;
// each struct's validate() is the one place its values are checked and throws
// convoy::ConfigError naming <prefix>.<field> and the value. The mission loader fills these
// from a mission file; the behaviours take them by value.

#include <string>
#include <string_view>
#include <vector>

#include "convoy/common/point2.h"

#include "convoy/common/param_fields.h"

namespace convoy::behaviours {

using convoy::Point2;

struct WaypointParams {
  std::vector<Point2> points;  ///< the circuit (a closed polygon when laps > 1)
  int laps = 1;                ///< times round the polygon; 1 = visit the points once
  double speed_mps = 1.2;
  double capture_radius_m = 3.0;  ///< a waypoint is reached inside this radius
  double slip_radius_m = 8.0;     ///< ... or inside this one once the range starts to grow
  double lead_distance_m = 6.0;   ///< steer at a point this far ahead on the track line
  double priority = 100.0;
  template <class S, class V>
  static void fields(S& s, V&& v) {
    v("laps", s.laps);
    v("speed_mps", s.speed_mps, in_range(0.1, 2.0));
    v("capture_radius_m", s.capture_radius_m, positive());
    v("slip_radius_m", s.slip_radius_m, positive());
    v("lead_distance_m", s.lead_distance_m, non_negative());
    v("priority", s.priority, positive());
  }
  void validate(const std::string& prefix = "waypoint") const;
};

/// Which convoy speed policy followers run.
enum class Policy { kBaseline, kPd, kPdPsc };
const char* to_string(Policy policy);
/// The policy named by to_string() ("baseline", "pd", "pd_psc"). Throws convoy::ConfigError
/// naming `key`, the text and the names allowed.
Policy policy_from_string(const std::string& text, const std::string& key = "policy");
/// Sets `out` to the policy named by to_string(); false if there is none.
bool from_string(std::string_view text, Policy& out);

struct ConvoyPdParams {
  double nominal_speed_mps = 1.2;  ///< u_n
  double max_speed_mps = 1.5;
  double ideal_range_m = 7.0;      ///< r_d
  double point_spacing_m = 1.0;    ///< Delta r: the leader seeds a point per this odometry
  double full_stop_range_m = 3.0;  ///< speed 0 at or inside this range along the trail
  double capture_range_m = 2.0;    ///< pop the next point inside this
  double slip_range_m = 10.0;      ///< ... or inside this and more than 90 deg off heading
  double max_lag_m = 20.0;         ///< drop old points when range > r_d + this
  double kp1 = 0.1;                ///< Eq. 2 gains
  double kp2 = 0.0;
  double kd1 = 0.1;
  double kd2 = 0.0;
  // Partial state coupling (Eq. 3 case II: direct neighbours; Eq. 4 case III: all).
  bool coupling = false;
  int coupling_case = 2;  ///< 2 or 3
  double kpc_lead = 0.0;  ///< leading-neighbour gains (the paper set them to 0)
  double kdc_lead = 0.0;
  double kpc_trail = 0.05;  ///< trailing-neighbour gains
  double kdc_trail = 0.0;
  double neighbour_timeout_s = 3.0;  ///< neighbour errors older than this are ignored
  /// Neighbours' range errors saturate at +- this in the coupling terms, so that one vehicle
  /// far off its slot (joining, or re-joining after a detour) cannot stall the convoy.
  double coupling_error_limit_m = 5.0;
  double error_publish_period_s = 0.5;
  double turn_rate_time_constant_s = 10.0;  ///< low-pass of the leader's embedded turn rate
  double empty_queue_speed_fraction = 0.5;  ///< speed = this x u_n when the queue is empty
  /// ... but with an empty queue and the target closer than this (straight line), hold
  /// station: there is no trail to follow yet, and closing in on a target that is still
  /// turning round in the start cluster only crowds it. At least full_stop_range_m; twice r_d.
  double empty_queue_hold_range_m = 14.0;
  /// While holding so before it has reached any trail, turn on the spot to face the target
  /// (the frontseat's pivot; the hull stays put), so that it sets off the right way round
  /// when the trail comes. false: hold on whatever heading it had.
  bool empty_queue_hold_pivot = false;
  double course_base_width_deg = 180.0;
  /// Steer at the first queued point at least this far away (pure pursuit along the trail);
  /// 0 steers at the next point, as the paper does. A lookahead of a few metres keeps a
  /// slow-yawing hull from snaking between 1 m points.
  double course_lookahead_m = 5.0;
  /// A follower's queue reaches only to its target (about r_d ahead; less for k >= 2, whose
  /// points arrive as the vehicle ahead passes them), so a lookahead beyond r_d was never met
  /// and the follower steered at a point a few metres off, snaking. With this > 0, when no
  /// queued point is course_lookahead_m away the trail is extended past its newest point along
  /// the chord over its last this-many metres, and the follower steers at the point of the
  /// extension course_lookahead_m away. 0 = off (steer at the newest point).
  double course_extension_chord_m = 0.0;
  /// Joining: a follower lagging beyond r_d + max lag, whose aim is the newest queued point
  /// and lies more than 90 deg off its heading (it must turn round), aims instead ahead of that
  /// point along its embedded heading, by as far as the trail's end will have grown at u_n
  /// when the follower gets there at max_speed_mps, at most this. It so turns round toward
  /// where it will join; steering at the point, the shorter turn can be the way away from
  /// the trail's growth (a U-turn's two ways differ by a few degrees). 0 = off.
  double join_turn_lead_m = 0.0;
  /// The leader waits for a vehicle rejoining its convoy after a partition: while such a
  /// follower lags its slot by more than wait_lag_m, the leader drives wait_gain x (lag -
  /// wait_lag_m) slower, at most wait_max_slowdown_mps. At full speed a follower closes on
  /// the convoy at only max - nominal (0.5 m/s for this hull). 0 gain: off. (Who rejoined is
  /// the agent's to say; a convoy that never split drives at the route's speed, as the
  /// paper's leader does.)
  double wait_lag_m = 2.0;
  double wait_gain = 0.1;  ///< (m/s) per metre
  double wait_max_slowdown_mps = 0.6;
  /// A vehicle lost from the convoy on its own (the rest still heard; a follower that hears
  /// nobody stops where it is) may only be cut off: the leader drives wait_lost_slowdown_mps
  /// slower for wait_lost_s from the loss, or until it is heard again, so that the convoy is
  /// not far off when it is. Not for a group lost at once (it may be driving on behind as a
  /// convoy of its own, which cannot see us) nor when the leader itself heard nobody.
  double wait_lost_slowdown_mps = 0.9;
  double wait_lost_s = 60.0;
  double wait_min_speed_mps = 0.3;  ///< the leader never waits slower than this
  /// The leader waits alike while its convoy first forms, but at most
  /// wait_formation_max_slowdown_mps slower (it still has to clear the start cluster): for up
  /// to wait_formation_s from taking the lead, until every follower of its chain reports a lag
  /// of at most wait_lag_m at once. 0 s: the paper's leader, which drives the route's speed
  /// from the start.
  double wait_formation_s = 0.0;
  double wait_formation_max_slowdown_mps = 0.6;
  double priority = 200.0;
  template <class S, class V>
  static void fields(S& s, V&& v) {
    v("nominal_speed_mps", s.nominal_speed_mps, in_range(0.1, 2.0));
    v("max_speed_mps", s.max_speed_mps, in_range(0.1, 2.0));
    v("ideal_range_m", s.ideal_range_m, positive());
    v("point_spacing_m", s.point_spacing_m, in_range(0.05, 50.0));
    v("full_stop_range_m", s.full_stop_range_m, non_negative());
    v("capture_range_m", s.capture_range_m, positive());
    v("slip_range_m", s.slip_range_m, positive());
    v("max_lag_m", s.max_lag_m, positive());
    v("kp1", s.kp1, non_negative());
    v("kp2", s.kp2, non_negative());
    v("kd1", s.kd1, non_negative());
    v("kd2", s.kd2, non_negative());
    v("coupling", s.coupling);
    v("coupling_case", s.coupling_case);
    v("kpc_lead", s.kpc_lead, non_negative());
    v("kdc_lead", s.kdc_lead, non_negative());
    v("kpc_trail", s.kpc_trail, non_negative());
    v("kdc_trail", s.kdc_trail, non_negative());
    v("neighbour_timeout_s", s.neighbour_timeout_s, positive());
    v("coupling_error_limit_m", s.coupling_error_limit_m, positive());
    v("error_publish_period_s", s.error_publish_period_s, positive());
    v("turn_rate_time_constant_s", s.turn_rate_time_constant_s, positive());
    v("empty_queue_speed_fraction", s.empty_queue_speed_fraction, in_range(0.0, 1.0));
    v("empty_queue_hold_range_m", s.empty_queue_hold_range_m, non_negative());
    v("empty_queue_hold_pivot", s.empty_queue_hold_pivot);
    v("course_base_width_deg", s.course_base_width_deg, in_range(1.0, 180.0));
    v("course_lookahead_m", s.course_lookahead_m, in_range(0.0, 50.0));
    v("course_extension_chord_m", s.course_extension_chord_m, in_range(0.0, 50.0));
    v("join_turn_lead_m", s.join_turn_lead_m, in_range(0.0, 100.0));
    v("wait_lag_m", s.wait_lag_m, non_negative());
    v("wait_gain", s.wait_gain, non_negative());
    v("wait_max_slowdown_mps", s.wait_max_slowdown_mps, in_range(0.0, 2.0));
    v("wait_lost_slowdown_mps", s.wait_lost_slowdown_mps, in_range(0.0, 2.0));
    v("wait_lost_s", s.wait_lost_s, in_range(0.0, 600.0));
    v("wait_min_speed_mps", s.wait_min_speed_mps, in_range(0.05, 2.0));
    v("wait_formation_s", s.wait_formation_s, in_range(0.0, 3600.0));
    v("wait_formation_max_slowdown_mps", s.wait_formation_max_slowdown_mps, in_range(0.0, 2.0));
    v("priority", s.priority, positive());
  }
  void validate(const std::string& prefix = "convoy_pd") const;
};

struct BaselineParams {
  double full_stop_range_m = 1.0;
  double slower_range_m = 6.5;
  double ideal_range_m = 7.0;
  double faster_range_m = 10.0;
  double full_lag_range_m = 45.0;
  double lag_speed_delta_mps = 0.75;
  double lead_speed_window_s = 2.0;  ///< the leader's speed is averaged over this
  double inter_mark_range_m = 3.0;   ///< drop a marker when the target is this far from the newest
  double capture_range_m = 3.0;
  double slip_range_m = 15.0;
  double tail_length_max_m = 10.0;
  /// Build a follower of a follower's tail from the markers its target removed (the
  /// authors' active_convoying: on in the MOOS-IvP run measured here, off by default in their
  /// code and in the paper's Table I). Off: every follower drops its own markers.
  bool active_convoying = true;
  double max_speed_mps = 1.5;
  /// Formation safety, not part of the compared policy: until the target has moved
  /// inter_mark_range_m (one marker, no trail yet), hold station while it is closer than this.
  double hold_range_m = 14.0;
  double course_base_width_deg = 180.0;
  double priority = 200.0;
  template <class S, class V>
  static void fields(S& s, V&& v) {
    v("full_stop_range_m", s.full_stop_range_m, non_negative());
    v("slower_range_m", s.slower_range_m, positive());
    v("ideal_range_m", s.ideal_range_m, positive());
    v("faster_range_m", s.faster_range_m, positive());
    v("full_lag_range_m", s.full_lag_range_m, positive());
    v("lag_speed_delta_mps", s.lag_speed_delta_mps, non_negative());
    v("lead_speed_window_s", s.lead_speed_window_s, positive());
    v("inter_mark_range_m", s.inter_mark_range_m, positive());
    v("capture_range_m", s.capture_range_m, positive());
    v("slip_range_m", s.slip_range_m, positive());
    v("tail_length_max_m", s.tail_length_max_m, positive());
    v("active_convoying", s.active_convoying);
    v("max_speed_mps", s.max_speed_mps, in_range(0.1, 2.0));
    v("hold_range_m", s.hold_range_m, non_negative());
    v("course_base_width_deg", s.course_base_width_deg, in_range(1.0, 180.0));
    v("priority", s.priority, positive());
  }
  void validate(const std::string& prefix = "baseline") const;
};

struct CollisionAvoidanceParams {
  double outer_range_m = 20.0;      ///< contacts beyond this are ignored (weight 0)
  double inner_range_m = 10.0;      ///< full weight at or inside this
  double completed_range_m = 25.0;  ///< a contact beyond this is forgotten
  double min_util_cpa_m = 4.0;      ///< CPA at or under this: utility 0
  double max_util_cpa_m = 8.0;      ///< CPA at or over this: utility 100
  double horizon_s = 30.0;          ///< CPA is sought over this look-ahead
  /// For a course already opening the range, whose CPA is "now" (the current range), the range
  /// committed_time_s ahead is used instead: with a contact close by, that is what tells an
  /// opening course from a parallel one. Closing courses always use their true CPA.
  double committed_time_s = 0.0;
  /// Own turn rate for the CPA of a course: ownship reaches the cell's course by turning the
  /// short way at this rate (moving along the turn's chord meanwhile), then runs straight.
  /// A course that would sweep the bow across a contact on the way is then seen as the danger
  /// it is. 0: ownship takes the cell's course at once (MOOS-IvP's straight-line CPA).
  double turn_rate_degps = 0.0;
  double contact_timeout_s = 5.0;  ///< contacts with older reports are ignored
  double priority = 200.0;
  template <class S, class V>
  static void fields(S& s, V&& v) {
    v("outer_range_m", s.outer_range_m, positive());
    v("inner_range_m", s.inner_range_m, positive());
    v("completed_range_m", s.completed_range_m, positive());
    v("min_util_cpa_m", s.min_util_cpa_m, non_negative());
    v("max_util_cpa_m", s.max_util_cpa_m, positive());
    v("horizon_s", s.horizon_s, positive());
    v("committed_time_s", s.committed_time_s, non_negative());
    v("turn_rate_degps", s.turn_rate_degps, in_range(0.0, 360.0));
    v("contact_timeout_s", s.contact_timeout_s, positive());
    v("priority", s.priority, positive());
  }
  void validate(const std::string& prefix = "collision_avoidance") const;
};

enum class OpRegionMode { kAllStop, kRecover };
const char* to_string(OpRegionMode mode);  ///< "all_stop", "recover"
/// Sets `out` to the mode named by to_string(); false if there is none.
bool from_string(std::string_view text, OpRegionMode& out);

struct OpRegionParams {
  std::vector<Point2> polygon;  ///< convex, either winding; empty = no operating region
  OpRegionMode mode = OpRegionMode::kAllStop;
  /// Enforce the region only once the vehicle has first been inside it (MOOS-IvP's
  /// trigger_on_poly_entry): the paper's start area lies on the region's edge.
  bool arm_on_entry = true;
  double priority = 300.0;  ///< weight of the recover objective
  /// Recover: every course within this of the way back in has the full course utility (it
  /// still heads in at least cos(this) as fast), so the other behaviours choose among them;
  /// beyond it the utility falls linearly to 0 at 180 deg off. 0 = a single peak at the way
  /// back. In [0, 90).
  double recover_course_tolerance_deg = 0.0;
  template <class S, class V>
  static void fields(S& s, V&& v) {
    v("mode", s.mode);
    v("arm_on_entry", s.arm_on_entry);
    v("priority", s.priority, positive());
    v("recover_course_tolerance_deg", s.recover_course_tolerance_deg);
  }
  void validate(const std::string& prefix = "op_region") const;
};

/// The safety guard (safety_guard.h): the last word on the helm's speed and course.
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
  /// An unseen contact (a possible stop) goes nowhere, so no margin is kept for where it may
  /// go: its clear, escape and escape-range distances are the ones above scaled by
  /// unseen_clear_distance_m / clear_distance_m, at most 1. (With 4 m for every contact, a
  /// stand-in leader crept up on and stopped short of where its lost leader may have stopped,
  /// on the route it had to drive: regrouping after a partition took a third longer.)
  double unseen_clear_distance_m = 2.0;
  /// A contact that gives way to this vehicle (helm::Contact::gives_way: behind it in the
  /// convoy's chain) and is abaft the beam keeps clear itself; this vehicle stands on and steps
  /// in only for a close call: the distances scaled as for an unseen contact, to
  /// stand_on_clear_distance_m.
  /// (Turning onto the trail in the start cluster, a vehicle held back for its own joining
  /// follower fell 10 m further behind.)
  double stand_on_clear_distance_m = 2.0;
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
  /// A contact's turn rate (contact_turn_rate_degps, from reports at most contact_turn_max_gap_s
  /// apart, clamped to max_contact_turn_rate_degps) dies away in the prediction with this time
  /// constant: at 4 s a hull turning at 10 deg/s is predicted to turn 40 deg more. 0 (the
  /// default): straight on. The close-quarters set of docs/autonomy.md uses 4 s with a 4 m
  /// clear distance (escape 3 m within 5 m) and the frontseat's brake; it is not the default
  /// yet, as it slows the regrouping after a partition.
  double contact_turn_time_constant_s = 0.0;
  double max_contact_turn_rate_degps = 20.0;
  double contact_turn_max_gap_s = 2.0;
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
  template <class S, class V>
  static void fields(S& s, V&& v) {
    v("enabled", s.enabled);
    v("clear_distance_m", s.clear_distance_m, positive());
    v("escape_distance_m", s.escape_distance_m, positive());
    v("escape_range_m", s.escape_range_m);
    v("unseen_clear_distance_m", s.unseen_clear_distance_m, positive());
    v("stand_on_clear_distance_m", s.stand_on_clear_distance_m, positive());
    v("horizon_s", s.horizon_s, positive());
    v("step_s", s.step_s, positive());
    v("speed_time_constant_s", s.speed_time_constant_s, positive());
    v("min_turn_radius_m", s.min_turn_radius_m, positive());
    v("turn_radius_per_speed_s", s.turn_radius_per_speed_s, non_negative());
    v("max_turn_rate_degps", s.max_turn_rate_degps, in_range(1e-3, 360.0));
    v("turn_time_constant_s", s.turn_time_constant_s, non_negative());
    v("speed_step_mps", s.speed_step_mps, positive());
    v("creep_speed_mps", s.creep_speed_mps, non_negative());
    v("course_step_deg", s.course_step_deg, in_range(0.1, 90.0));
    v("contact_timeout_s", s.contact_timeout_s, positive());
    v("contact_turn_time_constant_s", s.contact_turn_time_constant_s, non_negative());
    v("max_contact_turn_rate_degps", s.max_contact_turn_rate_degps, in_range(0.0, 360.0));
    v("contact_turn_max_gap_s", s.contact_turn_max_gap_s, positive());
    v("pivot", s.pivot);
    v("pivot_rate_degps", s.pivot_rate_degps, positive());
    v("pivot_time_constant_s", s.pivot_time_constant_s, positive());
    v("pivot_max_speed_mps", s.pivot_max_speed_mps, non_negative());
    v("pivot_done_deg", s.pivot_done_deg, in_range(1.0, 90.0));
  }
  void validate(const std::string& prefix = "safety_guard") const;  ///< ConfigError
};

}  // namespace convoy::behaviours
