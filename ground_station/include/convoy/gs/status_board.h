#pragma once
// The ground station's live view: the newest status and node report of every vehicle, drawn
// as a table (role, place, what it is doing, r_e, u_e, speed, queue, in range, silence). Pure.
//
// A follower is "in range" only while it convoys on its target's trail; one still joining
// shows "joining" and no range figures count for it. A vehicle not heard for stale_s is
// marked silent with the time since it was last heard.

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "convoy/fleet/messages.h"

namespace convoy::gs {

class StatusBoard {
 public:
  /// Keeps statuses and node reports (newest by stamp); ignores other messages.
  void update(const fleet::FleetMessage& message);
  /// The table at sim time now_s.
  std::string render(double now_s, double stale_s = 5.0) const;
  std::size_t vehicles() const;
  /// Every vehicle heard so far, by name.
  std::vector<std::string> names() const;
  /// Sim time of the newest status or node report from `name`, if any.
  std::optional<double> last_heard_s(const std::string& name) const;
  /// The newest status of `name`, if any.
  const fleet::ConvoyStatus* status(const std::string& name) const;
  /// The newest node report of `name`, if any.
  const fleet::NodeReport* report(const std::string& name) const;
  /// Every vehicle heard: the convoy's (leader and followers) by rank, then the rest by name.
  std::vector<std::string> convoy_order() const;
  /// True once a leader reports its route complete.
  bool route_complete() const;

 private:
  std::map<std::string, fleet::ConvoyStatus> status_;
  std::map<std::string, fleet::NodeReport> reports_;
};

/// "halted" when halted, else the activity's name ("convoying", ...).
std::string state_label(const fleet::ConvoyStatus& status);

}  // namespace convoy::gs
