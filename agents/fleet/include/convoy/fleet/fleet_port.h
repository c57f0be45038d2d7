#pragma once
// The agent's window on the fleet network. One implementation is the in-memory bus
// (memory_bus.h) for single-process runs; another puts the same port on DDS.

#include <string>
#include <vector>

#include "convoy/fleet/messages.h"

namespace convoy::fleet {

class FleetPort {
 public:
  virtual ~FleetPort() = default;
  /// Sends to every other participant (the radio is a broadcast medium; recipients filter).
  virtual void publish(const FleetMessage& message) = 0;
  /// Everything delivered since the last call, in delivery order.
  virtual std::vector<FleetMessage> take_inbox() = 0;
  /// Vehicles the network itself declared gone since the last call (DDS liveliness); the
  /// in-memory bus has no such signal and the agent falls back on silence.
  virtual std::vector<std::string> take_lost_peers() { return {}; }
};

}  // namespace convoy::fleet
