#include "convoy/gs/command_tracker.h"

#include <random>

namespace convoy::gs {

std::uint32_t new_command_id() {
  std::random_device device;
  std::uniform_int_distribution<std::uint32_t> id(1, 0xffffffffu);
  return id(device);
}

CommandTracker::CommandTracker(fleet::GroundCommand command, std::set<std::string> expected,
                               double resend_period_s)
    : command_(std::move(command)),
      expected_(std::move(expected)),
      resend_period_s_(resend_period_s) {}

bool CommandTracker::send_due(double now_s) {
  if (complete()) return false;
  if (sends_ > 0 && now_s - last_send_s_ < resend_period_s_) return false;
  last_send_s_ = now_s;
  ++sends_;
  return true;
}

void CommandTracker::update(const fleet::FleetMessage& message) {
  const auto* s = std::get_if<fleet::ConvoyStatus>(&message);
  if (s == nullptr || s->last_command_id != command_.command_id) return;
  if (expected_.count(s->vehicle) != 0) acknowledged_.insert(s->vehicle);
}

std::vector<std::string> CommandTracker::missing() const {
  std::vector<std::string> out;
  for (const std::string& v : expected_) {
    if (acknowledged_.count(v) == 0) out.push_back(v);
  }
  return out;
}

}  // namespace convoy::gs
