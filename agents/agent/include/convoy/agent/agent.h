#pragma once
// One vehicle's autonomy: helm + behaviours + auctions + frontseat, connected to the world only
// through ports — own navigation in, thruster command out, fleet messages in and out through a
// FleetPort (the in-memory bus or DDS). Call tick() once per control period with sim time.
//
// Roles follow the auctions: idle (no objective: all-stop) until it wins a task; the leader
// runs the waypoint behaviour and seeds trajectory points (ConvoyPD leader mode); followers run
// ConvoyPD (policies pd, pd_psc) or ConvoyBaseline (policy baseline). Collision avoidance and
// the operating region run in every role but idle. Every received sample is sanitised; bad
// ones are dropped and counted.
//
// Partitions: a follower whose leader is lost while it hears nobody at all is the one cut off,
// most likely: it stops, free, where the others expect a lost vehicle, and joins again by
// auction when it hears a convoy. A direct neighbour (target or follower) silent while others
// are still heard is lost after target_lost_timeout_s rather than peer_lost_timeout_s, so the
// one behind closes up (or leads on) before it falls far behind. A vehicle with nobody left
// behind it holds its trail for the next follower. A leader that hears the leader of another
// convoy ahead of it merges its convoy behind that one's tail (AuctionEngine::merge_behind);
// a leader (not a stand-in for a lost one) drives slower while one vehicle lost alone may come
// back, and, once vehicles lost are heard again, while any follower lags its slot
// (ConvoyPdParams wait_*; the latter for at most 120 s).
//
// Ground commands: each applies to one named vehicle or to all, and is applied once per
// command id (re-sent copies are ignored, so a late copy of an old halt cannot undo a resume).
// Halt gives zero thrust while the autonomy goes on (auctions, queues, reports), so resume
// picks up where the fleet is. Return leaves the convoy for good and drives to the home point
// (role returning), then holds there with zero thrust, driving back if it drifts off (home).
// A vehicle that hears another told to return, or sees it returning, takes it out of the chain
// as it would a lost one, but keeps avoiding it. The status after a command is sent at once
// and carries its id (the acknowledgement).

#include <cstdint>
#include <deque>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "convoy/agent/agent_params.h"
#include "convoy/auction/auction_engine.h"
#include "convoy/behaviours/collision_avoidance.h"
#include "convoy/behaviours/convoy_baseline.h"
#include "convoy/behaviours/convoy_pd.h"
#include "convoy/behaviours/op_region.h"
#include "convoy/behaviours/safety_guard.h"
#include "convoy/behaviours/waypoint.h"
#include "convoy/fleet/fleet_port.h"
#include "convoy/fleet/sanitize.h"
#include "convoy/frontseat/frontseat.h"
#include "convoy/helm/helm.h"

namespace convoy::agent {

/// Own navigation from the vehicle bus (the helm's view of it, sim-time stamped).
using NavInput = helm::OwnNav;

/// The role the agent has and reports.
using fleet::Role;
using fleet::to_string;

using fleet::RejectCounters;

struct AgentSnapshot {
  Role role = Role::kIdle;
  std::string target;
  std::string follower;
  int rank = 0;
  behaviours::ConvoyFollowState follow;
  helm::HelmDecision decision;
  frontseat::FrontseatOutput frontseat;
  bool halted = false;
  bool route_complete = false;  ///< leader: the waypoint behaviour finished
  fleet::Activity activity = fleet::Activity::kIdle;
  std::uint32_t last_command_id = 0;  ///< the last ground command applied
  /// What went to the frontseat, after the safety guard and any stop rule.
  double commanded_course_deg = 0.0;
  double commanded_speed_mps = 0.0;
  bool guard_slowed = false;  ///< the safety guard slowed the helm's speed this tick
  bool guard_turned = false;  ///< ... or turned to another course
  bool guard_pivot = false;   ///< ... turning on the spot to it first (boxed in)
  /// Trajectory points this vehicle queued as a follower, and those missing between them
  /// (PointQueue::points_missing), over the whole run.
  std::uint64_t points_queued = 0;
  std::uint64_t points_missing = 0;
};

class Agent {
 public:
  Agent(const AgentParams& params, fleet::FleetPort& fleet);  ///< validates params

  /// One control step at now_s with the latest navigation; returns the thruster command.
  frontseat::ThrusterPair tick(double now_s, const NavInput& nav);
  /// No navigation since the last tick (the hull's sensors or the sim server are gone) at
  /// now_s: only the frontseat runs, so its stale-input rule brings the thrusters to zero once
  /// the last input is older than frontseat.stale_timeout_s. Nothing else changes, nothing is
  /// published: the autonomy carries on at the next tick.
  frontseat::ThrusterPair hold(double now_s);

  const AgentSnapshot& snapshot() const { return snapshot_; }
  const RejectCounters& rejected() const { return rejected_; }
  const std::string& name() const { return params_.name; }
  const helm::Helm& helm() const { return helm_; }
  const auction::AuctionEngine& auction() const { return auction_; }
  /// Vehicles declared lost so far.
  std::vector<std::string> lost_peers() const;

 private:
  void handle(const fleet::FleetMessage& message);
  void apply_command(const fleet::GroundCommand& command);
  void start_return();
  /// Takes `name` out of the chain and re-targets (or takes the lead) as the chain now says.
  void drop_from_chain(const std::string& name);
  void lose_peer(const std::string& name);
  /// Adds to contact_list_ the unseen obstacles where `last` (its last report) may have stopped.
  void push_possible_stop(const helm::Contact& last, double now_s);
  fleet::Activity activity(const NavInput& nav);
  /// Zero thrust whatever the helm says when a hull is ahead inside the full-stop range: a
  /// follower's target (avoiding someone else must never push it into a target that stopped),
  /// or, on the way home, any contact the helm's course leads towards (others hold at homes
  /// close by; a course away from it is left free, so that nobody is stuck there).
  bool blocked_ahead(const NavInput& nav, double now_s) const;
  /// Some contact inside the full-stop range less than 60 deg off the heading.
  bool hull_close_ahead(const NavInput& nav) const;
  void check_silent_peers(double now_s);
  /// Leader: how much slower to drive while a vehicle lost alone may come back (lost_waits_)
  /// and while the convoy re-forms after vehicles were heard again (rejoined_s_); forgets
  /// the waits that are over.
  double wait_slowdown_mps(double now_s);
  void apply(const auction::Assignment& won);
  void publish_periodic(double now_s, const NavInput& nav);
  std::string behaviour_states() const;

  AgentParams params_;
  fleet::FleetPort& fleet_;
  helm::Helm helm_;
  auction::AuctionEngine auction_;
  frontseat::Frontseat frontseat_;
  behaviours::BhvWaypoint* waypoint_ = nullptr;
  behaviours::BhvWaypoint* return_home_ = nullptr;
  behaviours::BhvConvoyPd* convoy_pd_ = nullptr;
  behaviours::BhvConvoyBaseline* baseline_ = nullptr;
  behaviours::BhvCollisionAvoidance* avoid_ = nullptr;
  Role role_ = Role::kIdle;
  fleet::Task won_task_;  ///< the task this vehicle won (carries the route)
  /// Distance driven since it won that task: how far along the route a follower that takes
  /// the lead is (which lap), with last_position_.
  double travelled_m_ = 0.0;
  Point2 last_position_;
  double last_heading_deg_ = 0.0;
  double now_s_ = 0.0;  ///< the current tick's time, for the samples it handles
  bool have_position_ = false;
  bool halted_ = false;
  bool stand_in_leader_ = false;  ///< leads because its leader was lost (not by auction)
  std::optional<Point2> home_;
  bool at_home_ = false;
  bool approaching_ = false;               ///< within the approach radius, at the approach speed
  std::optional<double> blocked_since_s_;  ///< returning and held up by a hull ahead since
  double docking_off_until_s_ = -1.0;      ///< holding hulls are avoided again until then
  std::uint32_t last_command_id_ = 0;
  std::deque<std::uint32_t> applied_commands_;  ///< recent command ids, for re-sent copies
  bool status_due_ = false;                     ///< send the status on this tick
  std::map<std::string, helm::Contact> contacts_;
  std::map<std::string, helm::Contact> lost_;  ///< lost vehicles, where they were last seen
  std::map<std::string, double> rejoined_s_;   ///< heard again after lost: when
  double leading_since_s_ = 0.0;               ///< when this vehicle won the lead
  bool formation_waited_ = false;              ///< the first formation is over
  struct LostWait {
    double since_s;  ///< when it was lost
    bool alone;      ///< no other was lost meanwhile
  };
  std::map<std::string, LostWait> lost_waits_;  ///< lost from our chain while leading
  std::map<std::string, double> heard_s_;       ///< when anything was last heard from each
  double deaf_s_ = -1e9;                        ///< the last tick at which nobody was heard
  std::vector<helm::Contact> contact_list_;
  double last_node_report_s_ = -1e9;
  double last_status_s_ = -1e9;
  AgentSnapshot snapshot_;
  RejectCounters rejected_;
};

}  // namespace convoy::agent
