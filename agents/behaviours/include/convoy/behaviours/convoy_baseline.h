#pragma once
// ConvoyBaseline: the earlier MOOS-IvP swarm-toolbox convoy behaviour the paper compares
// against (convoy-facts section 2). The follower drops its own markers behind the target from
// the target's node reports (a marker whenever the target is inter_mark_range_m from the
// newest one); markers carry positions only, no leader dynamics. The aft marker is removed on
// capture, on slip (inside slip range and more than 90 deg off heading), and while the marker
// tail is longer than tail_length_max_m. Convoy range = |own -> aft marker| + tail length
// (+ newest marker -> target). Speed follows the banded policy on the target's speed averaged
// over lead_speed_window_s:
//   contact range <= full_stop          -> 0
//   convoy range  <= slower             -> lead * (range - full_stop) / (slower - full_stop)
//   convoy range  <= faster             -> lead
//   convoy range  <= full_lag           -> lead + lag_delta * (range - faster) / (full_lag -
//   faster) otherwise                           -> lead + lag_delta

#include <array>
#include <deque>
#include <string>

#include "convoy/behaviours/convoy_pd.h"
#include "convoy/behaviours/params.h"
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
  BhvConvoyBaseline(std::string name, const BaselineParams& params);  ///< validates params

  void make_follower(const std::string& target) {
    target_ = target;
    markers_.clear();
    speeds_.clear();
    trail_started_ = false;
    follow_ = ConvoyFollowState{};
  }
  const std::string& target() const { return target_; }

  helm::BehaviourOutput tick(const helm::HelmContext& ctx, helm::UtilityGrid& grid) override;

  const ConvoyFollowState& follow_state() const { return follow_; }
  std::size_t marker_count() const { return markers_.size(); }

 private:
  struct Marker {
    double x_m;
    double y_m;
  };
  struct SpeedSample {
    double stamp_s;
    double speed_mps;
  };

  BaselineParams params_;
  std::string target_;
  std::deque<Marker> markers_;
  std::deque<SpeedSample> speeds_;
  double last_report_stamp_s_ = -1e9;
  bool trail_started_ = false;  ///< the target has moved off its first marker
  ConvoyFollowState follow_;
};

}  // namespace convoy::behaviours
