#include "convoy/dds/vehicle_bus.h"

#include <cmath>

#include "convoy/dds/topics.h"
#include "convoy/dds/wire.h"
#include "convoy_typesPubSubTypes.h"

namespace convoy::dds {

using eprosima::fastrtps::types::ReturnCode_t;

namespace {

eprosima::fastrtps::Duration_t wall(double seconds) {
  const double whole = std::floor(seconds);
  return {static_cast<std::int32_t>(whole), static_cast<std::uint32_t>((seconds - whole) * 1e9)};
}

bool finite(std::initializer_list<double> values) {
  for (double v : values) {
    if (!std::isfinite(v)) return false;
  }
  return true;
}

}  // namespace

bool valid_nav(const NavState& n) {
  if (!finite({n.x_m, n.y_m, n.heading_deg, n.speed_mps, n.yaw_rate_degps, n.stamp_s})) {
    return false;
  }
  return std::abs(n.x_m) <= 1e6 && std::abs(n.y_m) <= 1e6 && n.heading_deg >= 0.0 &&
         n.heading_deg <= 360.0 && std::abs(n.speed_mps) <= 50.0 &&
         std::abs(n.yaw_rate_degps) <= 720.0 && n.stamp_s >= 0.0;
}

bool valid_thrust(double left_pct, double right_pct, double stamp_s) {
  return finite({left_pct, right_pct, stamp_s}) && std::abs(left_pct) <= 100.0 &&
         std::abs(right_pct) <= 100.0 && stamp_s >= 0.0;
}

class AgentBusLink::NavListener : public fdds::DataReaderListener {
 public:
  explicit NavListener(AgentBusLink& link) : link_(link) {}
  void on_data_available(fdds::DataReader*) override { link_.deliver(); }

 private:
  AgentBusLink& link_;
};

AgentBusLink::AgentBusLink(Participant& p, const std::string& vehicle)
    : participant_(p), vehicle_(vehicle), listener_(new NavListener(*this)) {
  auto* nav = p.topic<convoy_idl::NavigationStatePubSubType>(navigation_topic(vehicle));
  auto* cmd = p.topic<convoy_idl::ThrusterCommandPubSubType>(thruster_command_topic(vehicle));
  nav_r_ = p.reader(nav, kRoleNavigation);
  cmd_w_ = p.writer(cmd, kRoleThrusterCommand);
  nav_r_->get_statuscondition().set_enabled_statuses(fdds::StatusMask::data_available());
  waitset_.attach_condition(nav_r_->get_statuscondition());
}

AgentBusLink::~AgentBusLink() {
  stop_listening();
  waitset_.detach_condition(nav_r_->get_statuscondition());
}

std::optional<NavState> AgentBusLink::take_newest() {
  std::optional<NavState> newest;
  for (const auto& s : take_all<convoy_idl::NavigationState>(nav_r_, &participant_)) {
    const NavState n = nav_from_wire(s);
    if (s.vehicle() != vehicle_ || !valid_nav(n)) {
      ++rejected_;
      continue;
    }
    if (!newest || n.stamp_s > newest->stamp_s) newest = n;
  }
  return newest;
}

std::optional<NavState> AgentBusLink::wait_nav(double timeout_s) {
  if (auto newest = take_newest()) return newest;
  fdds::ConditionSeq active;
  waitset_.wait(active, wall(timeout_s));
  return take_newest();
}

void AgentBusLink::listen(std::function<void(const NavState&)> on_nav) {
  {
    std::lock_guard<std::mutex> lock(listen_mutex_);
    on_nav_ = std::move(on_nav);
  }
  // Samples already waiting are delivered with the next one (10 per sim second).
  nav_r_->set_listener(listener_.get(), fdds::StatusMask::data_available());
}

void AgentBusLink::stop_listening() {
  nav_r_->set_listener(nullptr, fdds::StatusMask::none());
  // Fast DDS 2.9 calls a reader's listener holding the reader's lock, which this takes: a
  // call that picked up the listener before it was unset has ended when it returns.
  nav_r_->get_unread_count();
  std::lock_guard<std::mutex> lock(listen_mutex_);
  on_nav_ = nullptr;
}

void AgentBusLink::deliver() {
  std::lock_guard<std::mutex> lock(listen_mutex_);
  if (!on_nav_) return;
  if (const auto newest = take_newest()) on_nav_(*newest);
}

void AgentBusLink::send(const frontseat::ThrusterPair& command, double stamp_s) {
  convoy_idl::ThrusterCommand w = thrust_to_wire(vehicle_, command, stamp_s);
  if (!cmd_w_->write(&w)) ++write_failures_;
}

SimBusLink::SimBusLink(Participant& p, const std::vector<std::string>& vehicles)
    : participant_(p), vehicles_(vehicles) {
  for (const std::string& v : vehicles) {
    auto* nav = p.topic<convoy_idl::NavigationStatePubSubType>(navigation_topic(v));
    auto* cmd = p.topic<convoy_idl::ThrusterCommandPubSubType>(thruster_command_topic(v));
    nav_w_.push_back(p.writer(nav, kRoleNavigation));
    cmd_r_.push_back(p.reader(cmd, kRoleThrusterCommand));
  }
}

void SimBusLink::publish_nav(std::size_t index, const NavState& nav,
                             double course_over_ground_deg) {
  convoy_idl::NavigationState w = nav_to_wire(vehicles_[index], nav, course_over_ground_deg);
  if (!nav_w_[index]->write(&w)) ++write_failures_;
}

bool SimBusLink::connected(std::size_t index) const {
  fdds::PublicationMatchedStatus pub;
  fdds::SubscriptionMatchedStatus sub;
  nav_w_[index]->get_publication_matched_status(pub);
  cmd_r_[index]->get_subscription_matched_status(sub);
  return pub.current_count > 0 && sub.current_count > 0;
}

std::vector<HullCommand> SimBusLink::take_commands() {
  std::vector<HullCommand> out;
  for (std::size_t i = 0; i < cmd_r_.size(); ++i) {
    std::optional<HullCommand> newest;
    for (const auto& s : take_all<convoy_idl::ThrusterCommand>(cmd_r_[i], &participant_)) {
      if (s.vehicle() != vehicles_[i] || !valid_thrust(s.left_pct(), s.right_pct(), s.stamp_s())) {
        ++rejected_;
        continue;
      }
      if (!newest || s.stamp_s() >= newest->stamp_s) {
        newest = HullCommand{i, s.left_pct(), s.right_pct(), s.stamp_s()};
      }
    }
    if (newest) out.push_back(*newest);
  }
  return out;
}

ClockWriter::ClockWriter(Participant& p) {
  writer_ = p.writer(p.topic<convoy_idl::SimClockPubSubType>(kSimClockTopic), kRoleSimClock);
}

void ClockWriter::publish(double sim_time_s, double warp, std::uint64_t step) {
  convoy_idl::SimClock c;
  c.sim_time_s(sim_time_s);
  c.warp(warp);
  c.step(step);
  if (!writer_->write(&c)) ++write_failures_;
}

ClockReader::ClockReader(Participant& p) {
  reader_ = p.reader(p.topic<convoy_idl::SimClockPubSubType>(kSimClockTopic), kRoleSimClock);
  reader_->get_statuscondition().set_enabled_statuses(fdds::StatusMask::data_available());
  waitset_.attach_condition(reader_->get_statuscondition());
}

std::optional<double> ClockReader::now_s(double timeout_s) {
  auto drain = [this] {
    for (const auto& c : take_all<convoy_idl::SimClock>(reader_)) {
      if (!std::isfinite(c.sim_time_s()) || c.sim_time_s() < 0.0 || !std::isfinite(c.warp()) ||
          c.warp() <= 0.0) {
        continue;
      }
      if (!last_s_ || c.sim_time_s() > *last_s_) last_s_ = c.sim_time_s();
      warp_ = c.warp();
    }
  };
  drain();
  if (!last_s_ && timeout_s > 0.0) {
    fdds::ConditionSeq active;
    waitset_.wait(active, wall(timeout_s));
    drain();
  }
  return last_s_;
}

}  // namespace convoy::dds
