#include "convoy/behaviours/convoy_baseline.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

#include "convoy/common/angles.h"

namespace convoy::behaviours {

double baseline_speed_mps(const BaselineParams& p, double lead, double range, double contact) {
  double speed = 0.0;
  if (contact <= p.full_stop_range_m) {
    speed = 0.0;
  } else if (range <= p.slower_range_m) {
    speed = lead * std::max(0.0, range - p.full_stop_range_m) /
            (p.slower_range_m - p.full_stop_range_m);
  } else if (range <= p.faster_range_m) {
    speed = lead;
  } else if (range <= p.full_lag_range_m) {
    speed = lead + p.lag_speed_delta_mps * (range - p.faster_range_m) /
                       (p.full_lag_range_m - p.faster_range_m);
  } else {
    speed = lead + p.lag_speed_delta_mps;
  }
  return std::clamp(speed, 0.0, p.max_speed_mps);
}

BaselineBand baseline_band(const BaselineParams& p, double range, double contact) {
  if (contact <= p.full_stop_range_m) return BaselineBand::kFullStop;
  if (range <= p.slower_range_m) return BaselineBand::kClose;
  if (range <= p.ideal_range_m) return BaselineBand::kIdealClose;
  if (range <= p.faster_range_m) return BaselineBand::kIdealFar;
  if (range <= p.full_lag_range_m) return BaselineBand::kFar;
  return BaselineBand::kFullLag;
}

std::array<float, helm::kSpeedCount> baseline_speed_utility(double desired, BaselineBand band) {
  double at_stop = 0.0;
  double at_top = 0.0;
  switch (band) {
    case BaselineBand::kFullStop: break;
    case BaselineBand::kClose: at_stop = 50.0; break;
    case BaselineBand::kIdealClose: at_stop = 25.0; break;
    case BaselineBand::kIdealFar: at_top = 25.0; break;
    case BaselineBand::kFar: at_top = 50.0; break;
    case BaselineBand::kFullLag: at_top = 75.0; break;
  }
  const double peak = std::isfinite(desired) ? std::clamp(desired, 0.0, helm::kMaxSpeedMps) : 0.0;
  std::array<float, helm::kSpeedCount> out{};
  for (int s = 0; s < helm::kSpeedCount; ++s) {
    const double v = helm::speed_of(s);
    double u = 100.0;
    if (v < peak) u = at_stop + (100.0 - at_stop) * v / peak;
    if (v > peak) u = 100.0 - (100.0 - at_top) * (v - peak) / (helm::kMaxSpeedMps - peak);
    out[static_cast<std::size_t>(s)] = static_cast<float>(u);
  }
  return out;
}

BhvConvoyBaseline::BhvConvoyBaseline(std::string name, std::string vehicle,
                                     const BaselineParams& params)
    : helm::Behaviour(std::move(name)), params_(params), vehicle_(std::move(vehicle)) {
  params_.validate();
}

void BhvConvoyBaseline::make_follower(const std::string& target) {
  target_ = target;
  markers_.clear();
  speeds_.clear();
  active_ = false;
  received_any_ = false;
  trail_started_ = false;
  follow_ = ConvoyFollowState{};
}

bool BhvConvoyBaseline::receive_marker(const fleet::TrajectoryPoint& marker) {
  if (!params_.active_convoying || target_.empty() || marker.sender != target_ ||
      marker.recipient != vehicle_) {
    return false;
  }
  if (received_any_ && marker.seq <= last_received_seq_) return false;  // resent or stale
  received_any_ = true;
  last_received_seq_ = marker.seq;
  if (!active_) markers_.clear();  // the passive tail gives way to the target's own
  active_ = true;
  markers_.push_back({marker.x_m, marker.y_m});
  return true;
}

std::vector<fleet::TrajectoryPoint> BhvConvoyBaseline::take_outgoing() {
  std::vector<fleet::TrajectoryPoint> out;
  out.swap(outgoing_);
  return out;
}

void BhvConvoyBaseline::hand_on(const Marker& removed, double now_s) {
  if (!params_.active_convoying || follower_.empty()) return;
  fleet::TrajectoryPoint p;
  p.sender = vehicle_;
  p.recipient = follower_;
  p.seq = next_seq_++;
  p.x_m = removed.x_m;
  p.y_m = removed.y_m;
  p.seed_time_s = now_s;  // when it was hit; no speed, heading or turn rate embedded
  outgoing_.push_back(std::move(p));
}

helm::BehaviourOutput BhvConvoyBaseline::tick(const helm::HelmContext& ctx,
                                              helm::UtilityGrid& grid) {
  const helm::Contact* target = nullptr;
  for (const helm::Contact& c : *ctx.contacts) {
    if (c.name == target_) target = &c;
  }
  if (target == nullptr) {
    follow_.valid = false;
    return {};
  }
  const double x = ctx.nav.x_m;
  const double y = ctx.nav.y_m;
  const auto add_passive_marker = [&] {
    // 1 m astern of the target, so the target itself can serve as the next marker.
    const double astern = deg_to_rad(target->heading_deg + 180.0);
    markers_.push_back({target->x_m + std::sin(astern), target->y_m + std::cos(astern)});
  };
  if (target->stamp_s > last_report_stamp_s_) {
    last_report_stamp_s_ = target->stamp_s;
    speeds_.push_back({target->stamp_s, target->speed_mps});
    if (!active_ && (markers_.empty() ||
                     std::hypot(target->x_m - markers_.back().x_m,
                                target->y_m - markers_.back().y_m) >= params_.inter_mark_range_m)) {
      add_passive_marker();
    }
  }
  while (!speeds_.empty() && speeds_.front().stamp_s < ctx.time_s - params_.lead_speed_window_s) {
    speeds_.pop_front();
  }
  double lead_speed = target->speed_mps;
  if (!speeds_.empty()) {
    double sum = 0.0;
    for (const SpeedSample& s : speeds_) sum += s.speed_mps;
    lead_speed = sum / static_cast<double>(speeds_.size());
  }

  const auto tail_length = [&] {
    double length = 0.0;
    double to_target = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < markers_.size(); ++i) {
      if (i > 0) {
        length += std::hypot(markers_[i].x_m - markers_[i - 1].x_m,
                             markers_[i].y_m - markers_[i - 1].y_m);
      }
      to_target = std::min(
          to_target, std::hypot(target->x_m - markers_[i].x_m, target->y_m - markers_[i].y_m));
    }
    return markers_.empty() ? 0.0 : length + to_target;
  };
  // Remove the aft marker on capture, slip, or an over-long tail; each goes to the follower.
  while (!markers_.empty()) {
    const Marker aft = markers_.front();
    const double d = std::hypot(aft.x_m - x, aft.y_m - y);
    bool remove = d <= params_.capture_range_m;
    if (!remove && d <= params_.slip_range_m) {
      const double off = wrap_deg_180(bearing_deg(aft.x_m - x, aft.y_m - y) - ctx.nav.heading_deg);
      remove = std::abs(off) > 90.0;
    }
    follow_.joined |= remove;  // captured or slipped: on the target's trail
    // A passive tail keeps its newest marker (the next report adds one); an active one may
    // empty, and then goes back to passive markers.
    if (!remove) {
      remove = (active_ || markers_.size() > 1) && tail_length() > params_.tail_length_max_m;
    }
    if (!remove) break;
    markers_.pop_front();
    hand_on(aft, ctx.time_s);
  }
  if (active_ && markers_.empty()) {
    active_ = false;
    add_passive_marker();
  }
  const double contact_range = std::hypot(target->x_m - x, target->y_m - y);
  double range = contact_range;
  double aim_x = target->x_m;
  double aim_y = target->y_m;
  if (!markers_.empty()) {
    range = std::hypot(markers_.front().x_m - x, markers_.front().y_m - y) + tail_length();
    aim_x = markers_.front().x_m;
    aim_y = markers_.front().y_m;
  }
  follow_.valid = true;
  follow_.queue_length = markers_.size();
  follow_.range_along_m = range;
  follow_.range_error_m = range - params_.ideal_range_m;
  follow_.speed_error_mps = lead_speed - ctx.nav.speed_mps;
  follow_.desired_speed_mps = baseline_speed_mps(params_, lead_speed, range, contact_range);
  trail_started_ = trail_started_ || markers_.size() >= 2;
  if (!trail_started_ && contact_range <= params_.hold_range_m) {
    follow_.desired_speed_mps = 0.0;
  }
  follow_.desired_course_deg = bearing_deg(aim_x - x, aim_y - y);
  const BaselineBand band = follow_.desired_speed_mps > 0.0
                                ? baseline_band(params_, range, contact_range)
                                : BaselineBand::kFullStop;
  return follow_objective(follow_, params_.course_base_width_deg, params_.priority,
                          baseline_speed_utility(follow_.desired_speed_mps, band), grid);
}

}  // namespace convoy::behaviours
