#pragma once
// The ground station's live view: the newest status and node report of every vehicle, drawn
// as a table (role, target, r_e, u_e, speed, in range). Pure code.

#include <map>
#include <string>

#include "convoy/fleet/messages.h"

namespace convoy::gs {

class StatusBoard {
 public:
  /// Keeps statuses and node reports (newest by stamp); ignores other messages.
  void update(const fleet::FleetMessage& message);
  /// The table at sim time now_s; a vehicle silent for more than stale_s is marked "silent".
  std::string render(double now_s, double stale_s = 5.0) const;
  std::size_t vehicles() const;
  /// True once the leader reports its route complete.
  bool route_complete() const;

 private:
  std::map<std::string, fleet::ConvoyStatus> status_;
  std::map<std::string, fleet::NodeReport> reports_;
};

}  // namespace convoy::gs
