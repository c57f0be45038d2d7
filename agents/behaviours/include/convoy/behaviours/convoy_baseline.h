#pragma once
// ConvoyBaseline: the earlier MOOS-IvP swarm-toolbox convoy behaviour the paper compares
// against (convoy-facts section 2). Markers carry positions only, no leader dynamics.
//
// Passive markers: the follower drops its own markers from the target's node reports, one
// 1 m astern of the target whenever the target is inter_mark_range_m from the newest one.
// Active markers (active_convoying, as the authors' behaviour has it): every marker a follower
// removes from its tail (captured, slipped or over the length) is handed to its own follower
// (take_outgoing), and a follower that receives markers from its target builds its tail from
// those instead (the passive ones are cleared on the first); a tail emptied by its length goes
// back to passive markers. The first follower's target, the leader, hands on none.
//
// The aft marker is removed on capture, on slip (inside slip range and more than 90 deg off
// heading), and while the tail is longer than tail_length_max_m. Tail length = the markers'
// chain + the least distance from any marker to the target (so an active marker the target
// has just hit, still ahead of it, counts as if astern: the authors' behaviour measures it so,
// and it brings a follower of a follower closer than its band says). Convoy range =
// |own -> aft marker| + tail length. Speed follows the banded policy on the target's speed
// averaged over lead_speed_window_s:
//   contact range <= full_stop          -> 0
//   convoy range  <= slower             -> lead * (range - full_stop) / (slower - full_stop)
//   convoy range  <= faster             -> lead
//   convoy range  <= full_lag           -> lead + lag_delta * (range - faster) / (full_lag -
//   faster) otherwise                           -> lead + lag_delta

#include <array>
#include <cstdint>
#include <deque>
#include <string>
#include <vector>

#include "convoy/behaviours/convoy_pd.h"
#include "convoy/behaviours/params.h"
#include "convoy/fleet/messages.h"
#include "convoy/helm/behaviour.h"
#include "convoy/helm/decision_domain.h"

namespace convoy::behaviours {

/// The banded speed policy above, as a pure function.
double baseline_speed_mps(const BaselineParams& p, double lead_speed_mps, double convoy_range_m,
                          double contact_range_m);

/// Which band of the policy a range falls in (the authors' correction modes).
enum class BaselineBand { kFullStop, kClose, kIdealClose, kIdealFar, kFar, kFullLag };
BaselineBand baseline_band(const BaselineParams& p, double convoy_range_m, double contact_range_m);

/// The speed objective, shaped as the authors' behaviour shapes it: 100 at the desired speed,
/// falling linearly to an end utility at a stop and at the domain's top speed, both 0 but for
/// the end the band corrects towards: close 50 and ideal-close 25 at a stop, ideal-far 25, far
/// 50 and full lag 75 at the top speed. Next to the helm's other objectives it leans the choice
/// the way the band corrects.
std::array<float, helm::kSpeedCount> baseline_speed_utility(double desired_speed_mps,
                                                            BaselineBand band);

class BhvConvoyBaseline : public helm::Behaviour {
 public:
  /// `vehicle` is this vehicle's name. Validates params.
  BhvConvoyBaseline(std::string name, std::string vehicle, const BaselineParams& params);

  /// Follows `target` from scratch: no markers, passive.
  void make_follower(const std::string& target);
  const std::string& target() const { return target_; }
  /// Who gets the markers this follower removes (empty: nobody, they are not sent).
  void set_follower(const std::string& follower) { follower_ = follower; }

  /// A marker from the fleet; kept only with active_convoying, from the target, meant for us
  /// and newer than the last one kept. Returns whether it was kept.
  bool receive_marker(const fleet::TrajectoryPoint& marker);
  /// Markers removed since the last call, addressed to the follower (positions only).
  std::vector<fleet::TrajectoryPoint> take_outgoing();

  helm::BehaviourOutput tick(const helm::HelmContext& ctx, helm::UtilityGrid& grid) override;

  const ConvoyFollowState& follow_state() const { return follow_; }
  std::size_t marker_count() const { return markers_.size(); }
  /// True while the tail is built from the target's markers.
  bool active() const { return active_; }

 private:
  struct Marker {
    double x_m;
    double y_m;
  };
  struct SpeedSample {
    double stamp_s;
    double speed_mps;
  };

  void hand_on(const Marker& removed, double now_s);

  BaselineParams params_;
  std::string vehicle_;
  std::string target_;
  std::string follower_;
  std::deque<Marker> markers_;  ///< front: aft (oldest)
  bool active_ = false;
  std::uint64_t last_received_seq_ = 0;
  bool received_any_ = false;
  std::uint64_t next_seq_ = 0;
  std::vector<fleet::TrajectoryPoint> outgoing_;
  std::deque<SpeedSample> speeds_;
  double last_report_stamp_s_ = -1e9;
  bool trail_started_ = false;  ///< the target has moved off its first marker
  ConvoyFollowState follow_;
};

}  // namespace convoy::behaviours
