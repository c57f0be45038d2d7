#pragma once
// The ConvoyPD behaviour (paper section III.C and IV), in one of two modes.
//
// Leader: passive (no objective). Seeds a trajectory point every point_spacing_m of odometry,
// embedding position, seed time, speed, heading and the turn rate low-pass filtered with
// turn_rate_time_constant_s, for its first follower.
//
// Follower: keeps the point queue fed by its target, pops captured/slipped points and forwards
// them to its own follower, measures the range along the trail, and returns a course peak at
// the bearing to the next point with a speed peak at u_d (Eq. 2, plus Eq. 3/4 coupling from
// fresh neighbour errors). The course is pure pursuit: the bearing to the first queued point
// course_lookahead_m away, or (course_extension_chord_m > 0) to the point that far on the
// trail extended past its newest point. With an empty queue it heads for the target at
// empty_queue_speed_fraction x u_n.
//
// Outgoing points (seeded or popped) are addressed to the follower; while no follower is known
// they are held back and released, in order, once set_follower() names one. When the follower
// changes (the old one was lost), the last points handed on are resent to the new one.

#include <cstdint>
#include <deque>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "convoy/behaviours/convoy_pd_law.h"
#include "convoy/behaviours/params.h"
#include "convoy/behaviours/point_queue.h"
#include "convoy/fleet/messages.h"
#include "convoy/helm/behaviour.h"

namespace convoy::behaviours {

enum class ConvoyRole { kNone, kLeader, kFollower };
const char* to_string(ConvoyRole role);

/// The follower's state after the last tick (for status reports and metrics).
struct ConvoyFollowState {
  double range_along_m = 0.0;
  double range_error_m = 0.0;
  double speed_error_mps = 0.0;
  double desired_speed_mps = 0.0;
  double desired_course_deg = 0.0;
  std::size_t queue_length = 0;
  bool valid = false;  ///< false until the target's position is known
  /// True once this vehicle has reached its target's trail (captured or slipped a point of
  /// it); until then it is joining, and its range is no measure of convoying.
  bool joined = false;
  /// True while the follower holds station for want of a trail (empty queue, target within
  /// the hold range): its speed is 0 and its course the bearing to the target.
  bool holding = false;
};

/// A follower's IvP objective (both convoy policies): a course peak at the desired course
/// (linear to 0 over course_base_width_deg) and a speed peak at the desired speed, coupled
/// 50/50, with the given priority weight.
helm::BehaviourOutput follow_objective(const ConvoyFollowState& state, double course_base_width_deg,
                                       double priority, helm::UtilityGrid& grid);
/// The same with the speed utility given (ConvoyBaseline's, shaped by its speed band).
helm::BehaviourOutput follow_objective(const ConvoyFollowState& state, double course_base_width_deg,
                                       double priority,
                                       const std::array<float, helm::kSpeedCount>& speed_utility,
                                       helm::UtilityGrid& grid);

class BhvConvoyPd : public helm::Behaviour {
 public:
  /// `vehicle` is this vehicle's name. Validates params.
  BhvConvoyPd(std::string name, std::string vehicle, const ConvoyPdParams& params);

  void make_leader(std::uint32_t convoy_id);
  /// Follows `target` at place `rank`. A vehicle that already follows keeps its queue and its
  /// `joined` state (a new target ahead on the same trail, after a loss).
  void make_follower(const std::string& target, int rank);
  /// Leaves the convoy: no role, no queue, nothing more sent.
  void leave();
  void set_follower(const std::string& follower);
  ConvoyRole role() const { return role_; }
  const std::string& target() const { return target_; }
  const std::string& follower() const { return follower_; }
  int rank() const { return rank_; }

  /// A point from the fleet; kept only if it comes from the target and is meant for us.
  void receive_point(const fleet::TrajectoryPoint& point);
  /// A neighbour's errors (any vehicle; ignored when coupling is off or it is our own).
  void receive_neighbour_error(const fleet::NeighbourError& error);
  /// A follower's range error as it last reported it, if within neighbour_timeout_s.
  std::optional<double> range_error_of(const std::string& vehicle, double now_s) const;
  /// Leader: how much slower to drive than the route's speed so that the worst of
  /// `stragglers` catches up (ConvoyPdParams wait_*), from their reported range errors.
  double wait_slowdown_mps(const std::vector<std::string>& stragglers, double now_s) const;

  /// Points to send now, addressed to the follower.
  std::vector<fleet::TrajectoryPoint> take_outgoing();
  /// This follower's errors, at most once per error_publish_period_s.
  std::optional<fleet::NeighbourError> take_error_report(double now_s);

  helm::BehaviourOutput tick(const helm::HelmContext& ctx, helm::UtilityGrid& grid) override;

  const ConvoyFollowState& follow_state() const { return follow_; }
  const PointQueue& queue() const { return queue_; }
  std::uint64_t points_seeded() const { return next_seq_; }

 private:
  void tick_leader(const helm::HelmContext& ctx);
  helm::BehaviourOutput tick_follower(const helm::HelmContext& ctx, helm::UtilityGrid& grid);
  void emit(fleet::TrajectoryPoint point);

  std::string vehicle_;
  ConvoyPdParams params_;
  ConvoyRole role_ = ConvoyRole::kNone;
  std::string target_;
  std::string follower_;
  int rank_ = 0;
  std::uint32_t convoy_id_ = 0;
  PointQueue queue_;
  // Leader state.
  std::uint64_t next_seq_ = 0;
  bool seeded_any_ = false;
  double odometry_since_seed_m_ = 0.0;
  double last_x_m_ = 0.0;
  double last_y_m_ = 0.0;
  double last_tick_s_ = 0.0;
  bool have_last_ = false;
  double turn_rate_filtered_degps_ = 0.0;
  // Follower state.
  std::map<std::string, fleet::NeighbourError> neighbours_;
  ConvoyFollowState follow_;
  double now_s_ = 0.0;
  double last_error_report_s_ = -1e9;
  std::vector<fleet::TrajectoryPoint> outgoing_;
  std::vector<fleet::TrajectoryPoint> held_;
  std::deque<fleet::TrajectoryPoint> recent_;
};

}  // namespace convoy::behaviours
