#include "convoy/agent/agent.h"

#include <algorithm>
#include <cmath>

#include "convoy/common/angles.h"
#include "convoy/common/validation.h"

namespace convoy::agent {

namespace {

// Command ids remembered so that re-sent copies are not applied twice; an operator never has
// this many commands in flight.
constexpr std::size_t kRememberedCommands = 256;
// A contact slower than this is holding still (a hull at its home, say).
constexpr double kHoldingSpeedMps = 0.1;
// Docking held up this long (sim s) by a holding hull: avoid it again for kDockingDetourS.
constexpr double kDockingBlockedS = 10.0;
constexpr double kDockingDetourS = 30.0;
// The leader waits this long at most (sim s) for a vehicle that rejoined after a partition.
constexpr double kRejoinWaitS = 120.0;
// Speed at which a returning vehicle turns away from a hull close ahead.
constexpr double kCloseTurnSpeedMps = 0.2;

// The vehicle a message comes from, for the kinds that name one.
const std::string* sender_of(const fleet::FleetMessage& message) {
  struct Visitor {
    const std::string* operator()(const fleet::TrajectoryPoint& m) const { return &m.sender; }
    const std::string* operator()(const fleet::NeighbourError& m) const { return &m.vehicle; }
    const std::string* operator()(const fleet::NodeReport& m) const { return &m.vehicle; }
    const std::string* operator()(const fleet::Bid& m) const { return &m.bidder; }
    const std::string* operator()(const fleet::ConvoyStatus& m) const { return &m.vehicle; }
    const std::string* operator()(const fleet::Task&) const { return nullptr; }
    const std::string* operator()(const fleet::GroundCommand&) const { return nullptr; }
  };
  return std::visit(Visitor{}, message);
}

// Of two convoys' leaders, whether `a` leads the one behind: b is ahead of a (less than
// 90 deg off a's heading) and a not ahead of b. Abreast or head-on, the later name. Both
// leaders, and both convoys' tails, come to the same answer.
bool convoy_behind(const helm::Contact& a, const helm::Contact& b) {
  const auto ahead = [](const helm::Contact& from, const helm::Contact& to) {
    return std::abs(wrap_deg_180(bearing_deg(to.x_m - from.x_m, to.y_m - from.y_m) -
                                 from.heading_deg)) < 90.0;
  };
  const bool b_ahead = ahead(a, b);
  return b_ahead != ahead(b, a) ? b_ahead : a.name > b.name;
}

}  // namespace

Agent::Agent(const AgentParams& params, fleet::FleetPort& fleet)
    : params_(params),
      fleet_(fleet),
      auction_(params.name, params.auction),
      frontseat_(params.frontseat) {
  params_.validate();
  const bool pd = params_.policy != behaviours::Policy::kBaseline;
  params_.convoy_pd.coupling = params_.policy == behaviours::Policy::kPdPsc;
  // The guard predicts the pivot the frontseat drives.
  params_.safety_guard.pivot_done_deg = params_.frontseat.pivot_done_deg;
  params_.safety_guard.pivot =
      params_.safety_guard.pivot && params_.frontseat.pivot_reverse_pct > 0.0;
  helm_.set_speed_between_steps(params_.helm_speed_between_steps);
  waypoint_ = helm_.add(std::make_unique<behaviours::BhvWaypoint>("waypoint", params_.waypoint));
  waypoint_->set_run_condition([this] { return role_ == Role::kLeader; });
  convoy_pd_ = helm_.add(
      std::make_unique<behaviours::BhvConvoyPd>("convoy_pd", params_.name, params_.convoy_pd));
  convoy_pd_->set_run_condition(
      [this, pd] { return role_ == Role::kLeader || (role_ == Role::kFollower && pd); });
  baseline_ = helm_.add(std::make_unique<behaviours::BhvConvoyBaseline>(
      "convoy_baseline", params_.name, params_.baseline));
  baseline_->set_run_condition([this, pd] { return role_ == Role::kFollower && !pd; });
  avoid_ = helm_.add(std::make_unique<behaviours::BhvCollisionAvoidance>(
      "collision_avoidance", params_.collision_avoidance));
  avoid_->set_run_condition([this] { return role_ != Role::kIdle; });
  auto* region =
      helm_.add(std::make_unique<behaviours::BhvOpRegion>("op_region", params_.op_region));
  region->set_run_condition([this] { return role_ != Role::kIdle; });
  behaviours::WaypointParams home = params_.waypoint;
  home.capture_radius_m = params_.return_home.arrive_radius_m;
  home.slip_radius_m = params_.return_home.slip_radius_m;
  home.speed_mps = params_.return_home.speed_mps;
  home.laps = 1;
  home.points = {params_.return_home.home.value_or(Point2{})};  // assigned again on return
  return_home_ = helm_.add(std::make_unique<behaviours::BhvWaypoint>("return_home", home));
  return_home_->set_run_condition([this] { return role_ == Role::kReturning && !at_home_; });
  home_ = params_.return_home.home;
}

void Agent::handle(const fleet::FleetMessage& message) {
  if (!fleet::sanitize(message, rejected_)) return;
  // Heard from a known contact (names from the network are kept only while they are ones).
  if (const std::string* from = sender_of(message); from && contacts_.count(*from) != 0) {
    heard_s_[*from] = now_s_;
  }
  if (const auto* p = std::get_if<fleet::TrajectoryPoint>(&message)) {
    // Under the baseline the points on the wire are the markers a follower removed.
    if (params_.policy == behaviours::Policy::kBaseline) {
      baseline_->receive_marker(*p);
    } else {
      convoy_pd_->receive_point(*p);
    }
  } else if (const auto* e = std::get_if<fleet::NeighbourError>(&message)) {
    convoy_pd_->receive_neighbour_error(*e);
  } else if (const auto* n = std::get_if<fleet::NodeReport>(&message)) {
    if (n->vehicle == params_.name) return;
    const auto lost = lost_.find(n->vehicle);
    if (lost != lost_.end()) {
      // Heard again after it was declared lost: it was cut off, not dead. It is a contact
      // again and may join the convoy again by auction (its old place is gone).
      if (n->stamp_s <= lost->second.stamp_s) return;  // an old report still in flight
      lost_.erase(lost);
      auction_.restore_vehicle(n->vehicle);
      rejoined_s_[n->vehicle] = now_s_;
      lost_waits_.erase(n->vehicle);
    }
    helm::Contact& c = contacts_[n->vehicle];
    if (n->stamp_s < c.stamp_s) return;  // out of order
    const double rate_degps =
        behaviours::contact_turn_rate_degps(params_.safety_guard, c, n->heading_deg, n->stamp_s);
    c = helm::Contact{n->vehicle, n->x_m, n->y_m, n->heading_deg, n->speed_mps, n->stamp_s};
    c.turn_rate_degps = rate_degps;
    // It left the convoy (a return command we may have missed): not a place to follow.
    if (n->role == Role::kReturning) drop_from_chain(n->vehicle);
    // Only what it says now counts below: a late copy from a partition is history.
    if (now_s_ - n->stamp_s > 2.0 * params_.contact_silent_s) return;
    // Free: it could join ours, at the tail.
    if (n->role == Role::kIdle) auction_.note_candidate(n->vehicle);
    // Leading a convoy of its own (a partition healed): the convoy behind joins the other's
    // tail as a block. Its leader bids for that; the other's tail re-opens for it.
    if (n->role == Role::kLeader && auction_.rank_of(n->vehicle) < 0) {
      const helm::Contact other{n->vehicle,     n->x_m,       n->y_m,
                                n->heading_deg, n->speed_mps, n->stamp_s};
      std::optional<helm::Contact> ours;  // our convoy's leader
      if (role_ == Role::kLeader && have_position_) {
        ours = helm::Contact{
            params_.name, last_position_.x_m, last_position_.y_m, last_heading_deg_, 0.0, 0.0};
      } else if (!auction_.chain().empty()) {
        const auto it = contacts_.find(auction_.chain().front());
        if (it != contacts_.end()) ours = it->second;
      }
      if (ours && convoy_behind(other, *ours)) auction_.note_candidate(n->vehicle);
      if (ours && role_ == Role::kLeader && convoy_behind(*ours, other)) {
        auction_.merge_behind(n->vehicle);
      }
    }
  } else if (const auto* t = std::get_if<fleet::Task>(&message)) {
    auction_.on_task(*t);
  } else if (const auto* b = std::get_if<fleet::Bid>(&message)) {
    auction_.on_bid(*b);
  } else if (const auto* g = std::get_if<fleet::GroundCommand>(&message)) {
    apply_command(*g);
  }
}

void Agent::apply_command(const fleet::GroundCommand& g) {
  if (g.command_id != 0) {
    if (std::find(applied_commands_.begin(), applied_commands_.end(), g.command_id) !=
        applied_commands_.end()) {
      // A re-sent copy: the issuer may have missed our acknowledgement, so repeat it now.
      if (g.command_id == last_command_id_) status_due_ = true;
      return;
    }
    applied_commands_.push_back(g.command_id);
    if (applied_commands_.size() > kRememberedCommands) applied_commands_.pop_front();
  }
  if (!g.applies_to(params_.name)) {
    if (g.kind == fleet::GroundCommandKind::kReturn) drop_from_chain(g.vehicle);
    return;
  }
  switch (g.kind) {
    case fleet::GroundCommandKind::kHalt: halted_ = true; break;
    case fleet::GroundCommandKind::kResume: halted_ = false; break;
    case fleet::GroundCommandKind::kReturn: start_return(); break;
  }
  last_command_id_ = g.command_id;
  status_due_ = true;
}

void Agent::push_possible_stop(const helm::Contact& last, double now_s) {
  // A silent hull ran on from its last report for a while (coasting at least, then perhaps
  // its report period and the thrusters' stale-command timeout) and stopped somewhere along
  // its heading: an unseen obstacle at both ends of the second half of that stretch and in
  // its middle.
  const double run_on_m = std::max(last.speed_mps, 0.0) * params_.lost_run_on_s;
  const double rad = deg_to_rad(last.heading_deg);
  for (const double f : {0.5, 0.75, 1.0}) {
    helm::Contact stop{last.name,
                       last.x_m + f * run_on_m * std::sin(rad),
                       last.y_m + f * run_on_m * std::cos(rad),
                       last.heading_deg,
                       0.0,
                       now_s};
    stop.unseen = true;
    contact_list_.push_back(std::move(stop));
    if (run_on_m <= 0.0) break;
  }
}

void Agent::start_return() {
  if (role_ == Role::kReturning) return;
  role_ = Role::kReturning;
  at_home_ = false;
  approaching_ = false;
  auction_.leave();
  convoy_pd_->leave();
  if (home_) return_home_->assign({*home_}, 1, params_.return_home.speed_mps);
}

std::vector<std::string> Agent::lost_peers() const {
  std::vector<std::string> out;
  for (const auto& [name, c] : lost_) out.push_back(name);
  return out;
}

void Agent::lose_peer(const std::string& name) {
  if (name == params_.name || lost_.count(name) != 0) return;
  const bool in_chain = auction_.rank_of(name) >= 0;
  const auto it = contacts_.find(name);
  if (it == contacts_.end() && !in_chain) return;  // never part of our world
  helm::Contact wreck;
  wreck.name = name;
  wreck.stamp_s = -1.0;  // position unknown: not an obstacle
  if (it != contacts_.end()) {
    wreck = it->second;
    contacts_.erase(it);
  }
  lost_[name] = wreck;  // keeps its last speed: how far it may have run on (see tick)
  // Leading, with others still heard: it may be cut off alone, stopped, and back soon.
  if (role_ == Role::kLeader && !stand_in_leader_ && in_chain && deaf_s_ < now_s_) {
    for (auto& [other, wait] : lost_waits_) wait.alone = false;  // a group went
    const bool alone = lost_waits_.empty();
    lost_waits_[name] = LostWait{now_s_, alone};
  }
  drop_from_chain(name);
}

void Agent::drop_from_chain(const std::string& name) {
  if (name == params_.name) return;
  auction_.remove_vehicle(name);
  if (role_ != Role::kFollower) return;
  const int rank = auction_.rank_of(params_.name);
  const std::string target = auction_.target_of(params_.name);
  if (rank == 0 && convoy_pd_->target() == name) {
    if (std::none_of(contacts_.begin(), contacts_.end(), [&](const auto& c) {
          return now_s_ - c.second.stamp_s <= params_.contact_silent_s;
        })) {
      // Everyone else went silent: this vehicle is the one cut off, most likely. It stops
      // where the others expect a lost vehicle to be, and joins again when it hears a convoy.
      role_ = Role::kIdle;
      auction_.release();
      convoy_pd_->leave();
      return;
    }
    // The leader is gone and this vehicle heads the chain now: it drives the rest of the
    // route, from the leg it is on (back to the first point would turn the convoy round).
    const auto& task = won_task_;
    role_ = Role::kLeader;
    stand_in_leader_ = true;
    waypoint_->resume(task.points, task.laps, task.speed_mps, last_position_, travelled_m_);
    convoy_pd_->make_leader(task.task_id);
    return;
  }
  if (rank > 0 && (target != convoy_pd_->target() || rank != convoy_pd_->rank())) {
    convoy_pd_->make_follower(target, rank);
    if (target != baseline_->target()) baseline_->make_follower(target);
  }
}

double Agent::wait_slowdown_mps(double now_s) {
  const behaviours::ConvoyPdParams& p = params_.convoy_pd;
  for (auto it = rejoined_s_.begin(); it != rejoined_s_.end();) {
    it = now_s - it->second > kRejoinWaitS ? rejoined_s_.erase(it) : std::next(it);
  }
  for (auto it = lost_waits_.begin(); it != lost_waits_.end();) {
    it = now_s - it->second.since_s > p.wait_lost_s ? lost_waits_.erase(it) : std::next(it);
  }
  double slowdown_mps = 0.0;
  if (!rejoined_s_.empty()) {
    // The convoy re-forms: wait for whoever lags most, the rejoined vehicles or one that fell
    // behind going round where a cut-off vehicle stopped. Over once every rejoined vehicle
    // is known to be close and no other lags.
    const std::vector<std::string>& chain = auction_.chain();
    slowdown_mps = convoy_pd_->wait_slowdown_mps(chain, now_s);
    const auto close = [&](const std::string& name, bool if_unknown) {
      const std::optional<double> r_e = convoy_pd_->range_error_of(name, now_s);
      return r_e ? *r_e <= p.wait_lag_m : if_unknown;
    };
    if (std::all_of(rejoined_s_.begin(), rejoined_s_.end(),
                    [&](const auto& r) { return close(r.first, false); }) &&
        std::all_of(chain.begin(), chain.end(),
                    [&](const std::string& name) { return close(name, true); })) {
      rejoined_s_.clear();
    }
  }
  if (!formation_waited_ && p.wait_formation_s > 0.0) {
    // The convoy first forms: wait for whoever lags most until every follower of the chain
    // is close at once.
    const std::vector<std::string>& chain = auction_.chain();
    const bool all_formed =
        chain.size() > 1 &&
        std::all_of(chain.begin() + 1, chain.end(), [&](const std::string& name) {
          const std::optional<double> r_e = convoy_pd_->range_error_of(name, now_s);
          return r_e && *r_e <= p.wait_lag_m;
        });
    if (all_formed || now_s - leading_since_s_ > p.wait_formation_s) {
      formation_waited_ = true;
    } else {
      slowdown_mps = std::max(slowdown_mps, std::min(convoy_pd_->wait_slowdown_mps(chain, now_s),
                                                     p.wait_formation_max_slowdown_mps));
    }
  }
  if (lost_waits_.size() == 1 && lost_waits_.begin()->second.alone) {
    slowdown_mps = std::max(slowdown_mps, p.wait_lost_slowdown_mps);
  }
  return slowdown_mps;
}

void Agent::check_silent_peers(double now_s) {
  // A direct neighbour in the chain (target or follower) that went silent while others are
  // still heard (it alone is cut off, or dead) is given up sooner: each second the follower
  // waits, the convoy ahead drives on and it, braking short of where the silent one may have
  // stopped, falls behind. Both neighbours decide alike, so the one ahead hands its trail on
  // to the one behind as that one starts to follow it.
  const std::string& target = convoy_pd_->target();
  const std::string follower = auction_.follower().value_or(std::string());
  const auto neighbour = [&](const std::string& name) {
    return (role_ == Role::kFollower && name == target) ||
           (role_ != Role::kIdle && name == follower);
  };
  // Silent: nothing at all heard from it (any message counts, not only its node reports: on
  // a lossy radio six reports in a row go missing now and then).
  const auto silent_s = [&](const std::string& name, const helm::Contact& c) {
    const auto heard = heard_s_.find(name);
    return now_s - std::max(c.stamp_s, heard == heard_s_.end() ? c.stamp_s : heard->second);
  };
  // Hearing nobody (a burst on every link, or this vehicle's own radio), nobody is singled
  // out: the short timeout counts only from when others were heard again, so that after an
  // outage everyone has that long to be heard before one is given up alone.
  if (std::none_of(contacts_.begin(), contacts_.end(), [&](const auto& c) {
        return silent_s(c.first, c.second) <= params_.contact_silent_s;
      })) {
    deaf_s_ = now_s;
  }
  std::vector<std::string> silent;
  for (const auto& [name, c] : contacts_) {
    const bool lone =
        neighbour(name) && std::any_of(contacts_.begin(), contacts_.end(), [&](const auto& other) {
          return other.first != name &&
                 silent_s(other.first, other.second) <= params_.contact_silent_s;
        });
    const bool lost =
        lone ? std::min(silent_s(name, c), now_s - deaf_s_) > params_.target_lost_timeout_s
             : silent_s(name, c) > params_.peer_lost_timeout_s;
    if (lost && auction_.rank_of(name) >= 0) silent.push_back(name);
  }
  for (const std::string& name : silent) lose_peer(name);
}

void Agent::apply(const auction::Assignment& won) {
  won_task_ = won.task;
  stand_in_leader_ = false;
  travelled_m_ = 0.0;
  if (won.leader) {
    role_ = Role::kLeader;
    leading_since_s_ = now_s_;
    formation_waited_ = false;
    waypoint_->assign(won.task.points, won.task.laps, won.task.speed_mps);
    convoy_pd_->make_leader(won.task.task_id);
  } else {
    role_ = Role::kFollower;
    convoy_pd_->make_follower(won.target, won.rank);
    baseline_->make_follower(won.target);
  }
}

std::string Agent::behaviour_states() const {
  std::string out;
  for (const auto& b : helm_.behaviours()) {
    if (!out.empty()) out += ',';
    out += b->name();
    out += ':';
    out += helm::to_string(b->state());
  }
  return out;
}

void Agent::publish_periodic(double now_s, const NavInput& nav) {
  // The baseline's leader hands on no trail: its first follower drops its own markers.
  const bool baseline = params_.policy == behaviours::Policy::kBaseline;
  for (fleet::TrajectoryPoint& p : convoy_pd_->take_outgoing()) {
    if (!baseline) fleet_.publish(std::move(p));
  }
  for (fleet::TrajectoryPoint& p : baseline_->take_outgoing()) fleet_.publish(std::move(p));
  if (auto e = convoy_pd_->take_error_report(now_s)) fleet_.publish(*e);
  if (now_s - last_node_report_s_ >= params_.node_report_period_s) {
    last_node_report_s_ = now_s;
    fleet_.publish(fleet::NodeReport{params_.name, nav.x_m, nav.y_m, nav.heading_deg, nav.speed_mps,
                                     now_s, role_});
  }
  if (status_due_ || now_s - last_status_s_ >= params_.status_period_s) {
    status_due_ = false;
    last_status_s_ = now_s;
    const behaviours::ConvoyFollowState& f = snapshot_.follow;
    fleet::ConvoyStatus s;
    s.vehicle = params_.name;
    s.role = role_;
    s.target = snapshot_.target;
    s.rank = snapshot_.rank;
    s.queue_length = static_cast<int>(f.queue_length);
    s.range_error_m = f.range_error_m;
    s.speed_error_mps = f.speed_error_mps;
    s.desired_speed_mps = snapshot_.decision.speed_mps;
    s.desired_heading_deg = snapshot_.decision.course_deg;
    s.activity = snapshot_.activity;
    s.in_range = s.activity == fleet::Activity::kConvoying &&
                 std::abs(f.range_error_m) <= params_.in_range_tolerance_m;
    s.behaviours = behaviour_states();
    s.stamp_s = now_s;
    s.peers_heard = static_cast<int>(contacts_.size());
    s.halted = halted_;
    s.last_command_id = last_command_id_;
    s.route_complete = snapshot_.route_complete;
    fleet_.publish(s);
  }
}

bool Agent::hull_close_ahead(const NavInput& nav) const {
  return std::any_of(contact_list_.begin(), contact_list_.end(), [&](const helm::Contact& c) {
    const double bearing = bearing_deg(c.x_m - nav.x_m, c.y_m - nav.y_m);
    return std::abs(wrap_deg_180(bearing - nav.heading_deg)) < 60.0 &&
           std::hypot(c.x_m - nav.x_m, c.y_m - nav.y_m) <= params_.convoy_pd.full_stop_range_m;
  });
}

bool Agent::blocked_ahead(const NavInput& nav, double now_s) const {
  // Within the full-stop range and less than cone_deg off the heading; with `course_free`,
  // only while the helm's course also leads towards it.
  const auto close_ahead = [&](const helm::Contact& c, double cone_deg, bool course_free) {
    const double bearing = bearing_deg(c.x_m - nav.x_m, c.y_m - nav.y_m);
    return std::abs(wrap_deg_180(bearing - nav.heading_deg)) < cone_deg &&
           (!course_free ||
            std::abs(wrap_deg_180(bearing - snapshot_.decision.course_deg)) < cone_deg) &&
           std::hypot(c.x_m - nav.x_m, c.y_m - nav.y_m) <= params_.convoy_pd.full_stop_range_m;
  };
  if (role_ == Role::kFollower) {
    // A silent target is left to the safety guard, which steers clear of where it may have
    // stopped; zero thrust here would take the rudder away too (a follower coasted straight
    // on and was boxed in behind its dead target).
    const auto it = contacts_.find(convoy_pd_->target());
    return it != contacts_.end() && now_s - it->second.stamp_s <= params_.contact_silent_s &&
           close_ahead(it->second, 90.0, false);
  }
  if (role_ != Role::kReturning) return false;
  return std::any_of(contact_list_.begin(), contact_list_.end(),
                     [&](const helm::Contact& c) { return close_ahead(c, 60.0, true); });
}

fleet::Activity Agent::activity(const NavInput& nav) {
  switch (role_) {
    case Role::kIdle: return fleet::Activity::kIdle;
    case Role::kLeader: return fleet::Activity::kLeading;
    case Role::kFollower: {
      const behaviours::ConvoyFollowState& f = snapshot_.follow;
      return f.valid && f.joined ? fleet::Activity::kConvoying : fleet::Activity::kJoining;
    }
    case Role::kReturning: break;
  }
  if (!home_) return fleet::Activity::kReturning;
  const double off_m = std::hypot(nav.x_m - home_->x_m, nav.y_m - home_->y_m);
  if (!at_home_ && !approaching_ && off_m <= params_.return_home.approach_radius_m) {
    approaching_ = true;  // the last metres slowly: a tighter turn, less to coast
    return_home_->assign({*home_}, 1, params_.return_home.approach_speed_mps);
  }
  if (!at_home_ && return_home_->state() == helm::BehaviourState::kComplete) at_home_ = true;
  if (at_home_ && off_m > params_.return_home.hold_radius_m) {
    at_home_ = false;  // drifted off: drive back
    approaching_ = false;
    return_home_->assign({*home_}, 1, params_.return_home.speed_mps);
  }
  return at_home_ ? fleet::Activity::kHome : fleet::Activity::kReturning;
}

frontseat::ThrusterPair Agent::hold(double now_s) {
  snapshot_.frontseat = frontseat_.update(now_s);
  return snapshot_.frontseat.thrusters;
}

frontseat::ThrusterPair Agent::tick(double now_s, const NavInput& nav) {
  if (!home_) {
    home_ = Point2{nav.x_m, nav.y_m};
    if (role_ == Role::kReturning) return_home_->assign({*home_}, 1, params_.return_home.speed_mps);
  }
  if (have_position_) {
    travelled_m_ += std::hypot(nav.x_m - last_position_.x_m, nav.y_m - last_position_.y_m);
  }
  last_position_ = Point2{nav.x_m, nav.y_m};
  last_heading_deg_ = nav.heading_deg;
  now_s_ = now_s;
  have_position_ = true;
  for (const fleet::FleetMessage& m : fleet_.take_inbox()) handle(m);
  for (const std::string& name : fleet_.take_lost_peers()) lose_peer(name);
  check_silent_peers(now_s);

  auction::AuctionEngine::Step step =
      auction_.tick(now_s, auction::Pose{nav.x_m, nav.y_m, nav.heading_deg});
  for (const fleet::FleetMessage& m : step.to_send) fleet_.publish(m);
  if (step.withdrawn) role_ = Role::kIdle;  // another vehicle's claim to our place won
  if (step.won) apply(*step.won);
  if (role_ == Role::kFollower) {
    // The chain grew ahead of this vehicle (its convoy merged behind another): the same
    // target, a new rank.
    const int rank = auction_.rank_of(params_.name);
    if (rank > 0 && rank != convoy_pd_->rank() &&
        auction_.target_of(params_.name) == convoy_pd_->target()) {
      convoy_pd_->make_follower(convoy_pd_->target(), rank);
    }
  }
  // With nobody behind it any more (all lost, or the one behind returned), the trail is held
  // for whoever follows next, instead of going on to the last follower: a leader cut off
  // from its convoy so gives it the trail it drove meanwhile when the two merge again.
  convoy_pd_->set_follower(auction_.follower().value_or(std::string()));
  baseline_->set_follower(convoy_pd_->follower());
  // Collision avoidance leaves the convoy law to space this vehicle from its target, and from
  // its follower while that one is astern and not already close (the vehicle behind keeps the
  // distance). A follower ahead of us or alongside (the convoy still forming) is avoided like
  // anyone else.
  std::vector<std::string> neighbours;
  if (!convoy_pd_->target().empty()) neighbours.push_back(convoy_pd_->target());
  const auto follower_it = contacts_.find(convoy_pd_->follower());
  if (follower_it != contacts_.end()) {
    const helm::Contact& f = follower_it->second;
    const double off_deg =
        wrap_deg_180(bearing_deg(f.x_m - nav.x_m, f.y_m - nav.y_m) - nav.heading_deg);
    const double range_m = std::hypot(f.x_m - nav.x_m, f.y_m - nav.y_m);
    if (std::abs(off_deg) > 90.0 && range_m > params_.collision_avoidance.min_util_cpa_m) {
      neighbours.push_back(f.name);
    }
  }
  // Docking: close to home, hulls already holding still (at homes near ours) are left to the
  // blocked-ahead stop; avoiding them by CPA would keep this vehicle circling its own home.
  if (approaching_ && now_s >= docking_off_until_s_) {
    for (const auto& [name, c] : contacts_) {
      if (c.speed_mps < kHoldingSpeedMps) neighbours.push_back(name);
    }
  }
  avoid_->set_ignored(std::move(neighbours));

  contact_list_.clear();
  for (const auto& [name, wreck] : lost_) {
    if (wreck.stamp_s >= 0.0) push_possible_stop(wreck, now_s);
  }
  // The auction's order is the precedence: a vehicle behind this one in the chain gives way.
  const int own_rank = auction_.rank_of(params_.name);
  for (auto it = contacts_.begin(); it != contacts_.end();) {
    const double silent_s = now_s - it->second.stamp_s;
    if (silent_s > params_.contact_timeout_s) {
      heard_s_.erase(it->first);
      it = contacts_.erase(it);
      continue;
    }
    // Silent a while, it may be running on or have stopped: both, until it is lost or heard.
    if (silent_s > params_.contact_silent_s) push_possible_stop(it->second, now_s);
    contact_list_.push_back(it->second);
    const int rank = auction_.rank_of(it->first);
    contact_list_.back().gives_way = own_rank >= 0 && rank > own_rank;
    ++it;
  }
  if (role_ == Role::kLeader) {
    // A stand-in leads what is left behind a lost leader, which may be driving on (only cut
    // off): waiting for its own stragglers would leave it further behind that one.
    const double slowdown_mps = stand_in_leader_ ? 0.0 : wait_slowdown_mps(now_s);
    const double route_mps = won_task_.speed_mps;
    waypoint_->set_speed_mps(
        slowdown_mps <= 0.0 ? route_mps
                            : std::min(route_mps, std::max(params_.convoy_pd.wait_min_speed_mps,
                                                           route_mps - slowdown_mps)));
  }
  helm::HelmContext ctx;
  ctx.time_s = now_s;
  ctx.nav = nav;
  ctx.contacts = &contact_list_;
  snapshot_.decision = helm_.tick(ctx);

  snapshot_.role = role_;
  snapshot_.halted = halted_;
  snapshot_.rank = convoy_pd_->rank();
  snapshot_.target = convoy_pd_->target();
  snapshot_.follower = convoy_pd_->follower();
  snapshot_.follow = params_.policy == behaviours::Policy::kBaseline ? baseline_->follow_state()
                                                                     : convoy_pd_->follow_state();
  snapshot_.route_complete =
      role_ == Role::kLeader && waypoint_->state() == helm::BehaviourState::kComplete;
  snapshot_.activity = activity(nav);
  snapshot_.last_command_id = last_command_id_;
  snapshot_.points_queued = convoy_pd_->queue().points_queued();
  snapshot_.points_missing = convoy_pd_->queue().points_missing();

  publish_periodic(now_s, nav);

  const bool blocked = blocked_ahead(nav, now_s);
  // A returning vehicle held up that long by a hull holding still between it and its home
  // gives collision avoidance that hull again for a while, to get round it.
  if (!blocked || role_ != Role::kReturning) {
    blocked_since_s_.reset();
  } else if (!blocked_since_s_) {
    blocked_since_s_ = now_s;
  } else if (now_s - *blocked_since_s_ > kDockingBlockedS) {
    docking_off_until_s_ = now_s + kDockingDetourS;
    blocked_since_s_.reset();
  }
  const bool stop = halted_ || snapshot_.decision.all_stop ||
                    snapshot_.activity == fleet::Activity::kHome || blocked;
  // Still pointing at a hull that close while the helm turns away: turn at a crawl, or the
  // turn itself carries the hull into it.
  double speed_mps = snapshot_.decision.speed_mps;
  if (role_ == Role::kReturning && hull_close_ahead(nav)) {
    speed_mps = std::min(speed_mps, kCloseTurnSpeedMps);
  }
  const behaviours::GuardResult guard = behaviours::guard_motion(
      params_.safety_guard, now_s, nav, snapshot_.decision.course_deg, speed_mps, contact_list_);
  snapshot_.guard_slowed = !stop && guard.slowed;
  snapshot_.guard_turned = !stop && guard.turned;
  // A pivot does not move the hull on, so it also frees a returning vehicle blocked by a hull
  // holding at its home: turned away from it, it is no longer blocked.
  const bool held = halted_ || snapshot_.decision.all_stop ||
                    snapshot_.activity == fleet::Activity::kHome ||
                    (blocked && role_ != Role::kReturning);
  snapshot_.guard_pivot = !held && guard.pivot;
  // A follower holding for want of a trail turns on the spot to face its target.
  const behaviours::ConvoyFollowState& follow = convoy_pd_->follow_state();
  const bool hold_pivot = !held && !stop && role_ == Role::kFollower &&
                          params_.policy != behaviours::Policy::kBaseline &&
                          params_.convoy_pd.empty_queue_hold_pivot && follow.valid &&
                          follow.holding && !follow.joined &&
                          std::max(nav.speed_mps, 0.0) <= params_.safety_guard.pivot_max_speed_mps;
  frontseat_.set_pivot(snapshot_.guard_pivot || hold_pivot);
  frontseat_.set_brake(snapshot_.guard_slowed && guard.heard_in_way);
  snapshot_.commanded_course_deg =
      stop && !snapshot_.guard_pivot ? snapshot_.decision.course_deg : guard.course_deg;
  snapshot_.commanded_speed_mps = stop ? 0.0 : guard.speed_mps;
  frontseat_.set_nav(nav);
  frontseat_.set_helm(snapshot_.commanded_course_deg, snapshot_.commanded_speed_mps, now_s);
  snapshot_.frontseat = frontseat_.update(now_s);
  return snapshot_.frontseat.thrusters;
}

}  // namespace convoy::agent
