#include "convoy/behaviours/convoy_pd.h"

#include <algorithm>
#include <cmath>

#include "convoy/common/angles.h"

namespace convoy::behaviours {

namespace {

// Points held back while no follower is known: a generous bound on the trail a late follower
// can still be given (10 km at 1 m spacing).
constexpr std::size_t kMaxHeldPoints = 10000;
// Points recently handed on, resent when the follower changes (the vehicle behind a lost one
// then gets the trail between the two): 200 points cover the gap at any sane spacing.
constexpr std::size_t kRecentPoints = 200;

// The point lookahead_m from (x, y) on the ray from the newest queued point along the chord
// over the trail's last chord_m; false when the queue holds fewer than two points or the
// newest point is already lookahead_m away.
bool extended_aim(const PointQueue& queue, double x_m, double y_m, double lookahead_m,
                  double chord_m, double& aim_x_m, double& aim_y_m) {
  const auto& pts = queue.points();
  if (pts.size() < 2) return false;
  const fleet::TrajectoryPoint& last = pts.back();
  std::size_t from = pts.size() - 1;
  double along_m = 0.0;
  while (from > 0 && along_m < chord_m) {
    along_m += std::hypot(pts[from].x_m - pts[from - 1].x_m, pts[from].y_m - pts[from - 1].y_m);
    --from;
  }
  const double cx = last.x_m - pts[from].x_m;
  const double cy = last.y_m - pts[from].y_m;
  const double chord_len_m = std::hypot(cx, cy);
  if (!(chord_len_m > 1e-6)) return false;
  const double ux = cx / chord_len_m;
  const double uy = cy / chord_len_m;
  // |w + d u| = lookahead with w = last - own: the positive root, which exists while
  // |w| < lookahead.
  const double wx = last.x_m - x_m;
  const double wy = last.y_m - y_m;
  const double wu = wx * ux + wy * uy;
  const double disc = wu * wu - (wx * wx + wy * wy) + lookahead_m * lookahead_m;
  if (disc < 0.0) return false;
  const double d = -wu + std::sqrt(disc);
  if (!(d > 0.0)) return false;
  aim_x_m = last.x_m + d * ux;
  aim_y_m = last.y_m + d * uy;
  return true;
}

// Where a follower turning round to join aims: ahead of the newest point p along its embedded
// heading, by how far the trail's end will have grown (at u_n) when this vehicle gets there
// (at max speed), capped at join_turn_lead_m. With k = max / u_n > 1 that lead d solves
// |w + d u| = k d for w = p - own: (k^2 - 1) d^2 - 2 (w.u) d - |w|^2 = 0.
void join_turn_aim(const fleet::TrajectoryPoint& p, double x_m, double y_m,
                   const ConvoyPdParams& params, double& aim_x_m, double& aim_y_m) {
  const double ux = std::sin(deg_to_rad(p.heading_deg));
  const double uy = std::cos(deg_to_rad(p.heading_deg));
  const double wx = p.x_m - x_m;
  const double wy = p.y_m - y_m;
  const double ratio = params.max_speed_mps / params.nominal_speed_mps;
  const double a = ratio * ratio - 1.0;
  const double wu = wx * ux + wy * uy;
  double lead_m = params.join_turn_lead_m;
  if (a > 1e-9) {
    lead_m = std::min(lead_m, (wu + std::sqrt(wu * wu + a * (wx * wx + wy * wy))) / a);
  }
  lead_m = std::max(lead_m, 0.0);
  aim_x_m = p.x_m + lead_m * ux;
  aim_y_m = p.y_m + lead_m * uy;
}

}  // namespace

helm::BehaviourOutput follow_objective(const ConvoyFollowState& state, double course_base_width_deg,
                                       double priority, helm::UtilityGrid& grid) {
  return follow_objective(state, course_base_width_deg, priority,
                          helm::speed_peak({state.desired_speed_mps, 0.2, 1.0, 20.0}), grid);
}

helm::BehaviourOutput follow_objective(const ConvoyFollowState& state, double course_base_width_deg,
                                       double priority,
                                       const std::array<float, helm::kSpeedCount>& speed_utility,
                                       helm::UtilityGrid& grid) {
  grid.set_coupled(helm::course_peak({state.desired_course_deg, 0.0, course_base_width_deg, 0.0}),
                   speed_utility, 1.0, 1.0);
  helm::BehaviourOutput out;
  out.has_objective = true;
  out.priority_weight = priority;
  return out;
}

const char* to_string(ConvoyRole role) {
  switch (role) {
    case ConvoyRole::kNone: return "none";
    case ConvoyRole::kLeader: return "leader";
    case ConvoyRole::kFollower: return "follower";
  }
  return "unknown";
}

BhvConvoyPd::BhvConvoyPd(std::string name, std::string vehicle, const ConvoyPdParams& params)
    : helm::Behaviour(std::move(name)),
      vehicle_(std::move(vehicle)),
      params_(params),
      queue_(QueueGeometry{params.capture_range_m, params.slip_range_m, params.ideal_range_m,
                           params.max_lag_m}) {
  params_.validate();
}

void BhvConvoyPd::make_leader(std::uint32_t convoy_id) {
  role_ = ConvoyRole::kLeader;
  convoy_id_ = convoy_id;
  target_.clear();
  rank_ = 0;
  // A follower taking the lead numbers on from the points it had: its followers' queues
  // hold those, and would drop points numbered below them.
  if (const auto newest = queue_.newest_seq()) next_seq_ = std::max(next_seq_, *newest + 1);
  queue_.clear();
}

void BhvConvoyPd::make_follower(const std::string& target, int rank) {
  if (role_ != ConvoyRole::kFollower) follow_ = ConvoyFollowState{};
  role_ = ConvoyRole::kFollower;
  target_ = target;
  rank_ = rank;
}

void BhvConvoyPd::leave() {
  role_ = ConvoyRole::kNone;
  target_.clear();
  follower_.clear();
  rank_ = 0;
  queue_.clear();
  follow_ = ConvoyFollowState{};
  outgoing_.clear();
  held_.clear();
  recent_.clear();
}

void BhvConvoyPd::set_follower(const std::string& follower) {
  if (follower == follower_) return;
  const bool replaced = !follower_.empty() && !follower.empty();
  follower_ = follower;
  if (replaced) {
    for (fleet::TrajectoryPoint p : recent_) {
      p.recipient = follower_;
      outgoing_.push_back(std::move(p));
    }
  }
  for (fleet::TrajectoryPoint& p : held_) {
    p.sender = vehicle_;
    p.recipient = follower_;
    outgoing_.push_back(std::move(p));
  }
  held_.clear();
}

void BhvConvoyPd::emit(fleet::TrajectoryPoint point) {
  point.sender = vehicle_;
  if (follower_.empty()) {
    if (held_.size() < kMaxHeldPoints) held_.push_back(std::move(point));
    return;
  }
  point.recipient = follower_;
  recent_.push_back(point);
  if (recent_.size() > kRecentPoints) recent_.pop_front();
  outgoing_.push_back(std::move(point));
}

void BhvConvoyPd::receive_point(const fleet::TrajectoryPoint& point) {
  if (role_ != ConvoyRole::kFollower || point.sender != target_ || point.recipient != vehicle_) {
    return;
  }
  queue_.push(point);
}

void BhvConvoyPd::receive_neighbour_error(const fleet::NeighbourError& error) {
  if (error.vehicle == vehicle_) return;
  neighbours_[error.vehicle] = error;
}

std::optional<double> BhvConvoyPd::range_error_of(const std::string& vehicle, double now_s) const {
  const auto it = neighbours_.find(vehicle);
  if (it == neighbours_.end() || it->second.rank < 1 ||
      now_s - it->second.stamp_s > params_.neighbour_timeout_s) {
    return std::nullopt;
  }
  return it->second.range_error_m;
}

double BhvConvoyPd::wait_slowdown_mps(const std::vector<std::string>& stragglers,
                                      double now_s) const {
  if (role_ != ConvoyRole::kLeader) return 0.0;
  double lag_m = 0.0;
  for (const std::string& name : stragglers) {
    if (const auto r_e = range_error_of(name, now_s)) lag_m = std::max(lag_m, *r_e);
  }
  return std::clamp(params_.wait_gain * (lag_m - params_.wait_lag_m), 0.0,
                    params_.wait_max_slowdown_mps);
}

std::vector<fleet::TrajectoryPoint> BhvConvoyPd::take_outgoing() {
  std::vector<fleet::TrajectoryPoint> out;
  out.swap(outgoing_);
  return out;
}

std::optional<fleet::NeighbourError> BhvConvoyPd::take_error_report(double now_s) {
  if (role_ != ConvoyRole::kFollower || !follow_.valid) return std::nullopt;
  if (now_s - last_error_report_s_ < params_.error_publish_period_s) return std::nullopt;
  last_error_report_s_ = now_s;
  return fleet::NeighbourError{vehicle_, rank_, follow_.range_error_m, follow_.speed_error_mps,
                               now_s};
}

helm::BehaviourOutput BhvConvoyPd::tick(const helm::HelmContext& ctx, helm::UtilityGrid& grid) {
  now_s_ = ctx.time_s;
  if (role_ == ConvoyRole::kLeader) {
    tick_leader(ctx);
    return {};
  }
  if (role_ == ConvoyRole::kFollower) return tick_follower(ctx, grid);
  return {};
}

void BhvConvoyPd::tick_leader(const helm::HelmContext& ctx) {
  const helm::OwnNav& nav = ctx.nav;
  if (have_last_) {
    const double dt = ctx.time_s - last_tick_s_;
    if (dt > 0.0) {
      const double keep = std::exp(-dt / params_.turn_rate_time_constant_s);
      turn_rate_filtered_degps_ =
          turn_rate_filtered_degps_ * keep + nav.yaw_rate_degps * (1.0 - keep);
    }
    odometry_since_seed_m_ += std::hypot(nav.x_m - last_x_m_, nav.y_m - last_y_m_);
  }
  have_last_ = true;
  last_x_m_ = nav.x_m;
  last_y_m_ = nav.y_m;
  last_tick_s_ = ctx.time_s;
  if (seeded_any_ && odometry_since_seed_m_ < params_.point_spacing_m) return;
  fleet::TrajectoryPoint p;
  p.convoy_id = convoy_id_;
  p.seq = next_seq_++;
  p.x_m = nav.x_m;
  p.y_m = nav.y_m;
  p.seed_time_s = ctx.time_s;
  p.speed_mps = nav.speed_mps;
  p.heading_deg = nav.heading_deg;
  p.turn_rate_degps = turn_rate_filtered_degps_;
  seeded_any_ = true;
  odometry_since_seed_m_ = 0.0;
  emit(std::move(p));
}

helm::BehaviourOutput BhvConvoyPd::tick_follower(const helm::HelmContext& ctx,
                                                 helm::UtilityGrid& grid) {
  const helm::OwnNav& nav = ctx.nav;
  for (fleet::TrajectoryPoint& p : queue_.update(nav.x_m, nav.y_m, nav.heading_deg)) {
    follow_.joined = true;
    emit(p);
  }

  // Where the target is: its latest node report, else the newest queued point.
  const helm::Contact* target = nullptr;
  for (const helm::Contact& c : *ctx.contacts) {
    if (c.name == target_) target = &c;
  }
  double tx = 0.0, ty = 0.0;
  if (target != nullptr) {
    tx = target->x_m;
    ty = target->y_m;
  } else if (!queue_.empty()) {
    tx = queue_.points().back().x_m;
    ty = queue_.points().back().y_m;
  } else {
    follow_.valid = false;
    return {};
  }
  for (fleet::TrajectoryPoint& p : queue_.drop_lagging(nav.x_m, nav.y_m, tx, ty)) emit(p);

  follow_.valid = true;
  follow_.queue_length = queue_.size();
  follow_.range_along_m = queue_.range_along_m(nav.x_m, nav.y_m, tx, ty);
  follow_.range_error_m = follow_.range_along_m - params_.ideal_range_m;
  follow_.holding = false;
  if (queue_.empty()) {
    follow_.speed_error_mps = 0.0;
    follow_.desired_speed_mps = params_.empty_queue_speed_fraction * params_.nominal_speed_mps;
    // No trail yet (the target has not reached it): closing in on a target that is still
    // manoeuvring only crowds it, so hold station unless it is well beyond the follow range.
    if (follow_.range_along_m <= params_.empty_queue_hold_range_m) {
      follow_.desired_speed_mps = 0.0;
      follow_.holding = true;
    }
    follow_.desired_course_deg = bearing_deg(tx - nav.x_m, ty - nav.y_m);
  } else {
    const fleet::TrajectoryPoint& next = queue_.front();
    follow_.speed_error_mps = next.speed_mps - nav.speed_mps;
    std::vector<NeighbourState> fresh;
    for (const auto& [name, e] : neighbours_) {
      if (ctx.time_s - e.stamp_s <= params_.neighbour_timeout_s) {
        fresh.push_back({e.rank, e.range_error_m, e.speed_error_mps});
      }
    }
    follow_.desired_speed_mps = convoy_desired_speed_mps(params_, follow_.range_along_m,
                                                         follow_.speed_error_mps, rank_, fresh);
    // The target may stray off its own trail (a loop, an avoidance manoeuvre): never close in
    // on it in a straight line either. A target that close behind us (the convoy still
    // forming) is not run into by going on, and stopping would block its way forward: clear
    // the way at the empty-queue speed instead.
    const double off_bow_deg =
        wrap_deg_180(bearing_deg(tx - nav.x_m, ty - nav.y_m) - nav.heading_deg);
    const double straight_m = std::hypot(tx - nav.x_m, ty - nav.y_m);
    if (std::abs(off_bow_deg) >= 90.0 && straight_m <= params_.full_stop_range_m) {
      follow_.desired_speed_mps =
          std::max(follow_.desired_speed_mps,
                   params_.empty_queue_speed_fraction * params_.nominal_speed_mps);
    } else if (straight_m <= params_.full_stop_range_m) {
      follow_.desired_speed_mps = 0.0;
    }
    const fleet::TrajectoryPoint* aim = &next;
    bool reached = false;
    for (const fleet::TrajectoryPoint& p : queue_.points()) {
      aim = &p;
      if (std::hypot(p.x_m - nav.x_m, p.y_m - nav.y_m) >= params_.course_lookahead_m) {
        reached = true;
        break;
      }
    }
    double aim_x_m = aim->x_m;
    double aim_y_m = aim->y_m;
    if (!reached && params_.course_extension_chord_m > 0.0) {
      extended_aim(queue_, nav.x_m, nav.y_m, params_.course_lookahead_m,
                   params_.course_extension_chord_m, aim_x_m, aim_y_m);
    }
    const double limit_m = params_.ideal_range_m + params_.max_lag_m;
    if (params_.join_turn_lead_m > 0.0 && reached && aim == &queue_.points().back() &&
        follow_.range_along_m > limit_m &&
        std::abs(wrap_deg_180(bearing_deg(aim_x_m - nav.x_m, aim_y_m - nav.y_m) -
                              nav.heading_deg)) > 90.0) {
      join_turn_aim(*aim, nav.x_m, nav.y_m, params_, aim_x_m, aim_y_m);
    }
    follow_.desired_course_deg = bearing_deg(aim_x_m - nav.x_m, aim_y_m - nav.y_m);
  }
  return follow_objective(follow_, params_.course_base_width_deg, params_.priority, grid);
}

}  // namespace convoy::behaviours
