#pragma once
// One operator command, from the first send until every vehicle it is for has acknowledged it
// (its status carries the command's id) or the operator's patience runs out. Pure: the caller
// feeds it the fleet's messages and a clock, and sends when told to.
//
// Commands travel on a reliable but volatile topic, so a copy sent before a vehicle's reader
// was discovered, or lost on a radio that dropped it past DDS's repairs, never arrives; the
// tracker re-sends the same command (same id: the vehicles apply it once) every
// resend_period_s until everyone it waits for has answered.

#include <cstdint>
#include <set>
#include <string>
#include <vector>

#include "convoy/fleet/messages.h"

namespace convoy::gs {

/// A fresh non-zero command id (random: ids from different ground stations must not collide).
std::uint32_t new_command_id();

class CommandTracker {
 public:
  /// `expected`: the vehicles that must acknowledge (the command's vehicle, or the whole fleet).
  CommandTracker(fleet::GroundCommand command, std::set<std::string> expected,
                 double resend_period_s = 0.5);

  /// True when the command should be (re-)sent at time now_s (any monotonic clock, seconds).
  bool send_due(double now_s);
  /// Takes acknowledgements from vehicles' statuses; ignores every other message.
  void update(const fleet::FleetMessage& message);

  const fleet::GroundCommand& command() const { return command_; }
  bool complete() const { return acknowledged_.size() == expected_.size(); }
  const std::set<std::string>& acknowledged() const { return acknowledged_; }
  /// Expected vehicles that have not acknowledged, by name.
  std::vector<std::string> missing() const;
  int sends() const { return sends_; }

 private:
  fleet::GroundCommand command_;
  std::set<std::string> expected_;
  std::set<std::string> acknowledged_;
  double resend_period_s_;
  double last_send_s_ = 0.0;
  int sends_ = 0;
};

}  // namespace convoy::gs
