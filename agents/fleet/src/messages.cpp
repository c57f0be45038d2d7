#include "convoy/fleet/messages.h"

namespace convoy::fleet {

const char* kind_name(const FleetMessage& message) {
  struct Visitor {
    const char* operator()(const TrajectoryPoint&) const { return "trajectory_point"; }
    const char* operator()(const NeighbourError&) const { return "neighbour_error"; }
    const char* operator()(const NodeReport&) const { return "node_report"; }
    const char* operator()(const Task&) const { return "task"; }
    const char* operator()(const Bid&) const { return "bid"; }
    const char* operator()(const ConvoyStatus&) const { return "convoy_status"; }
    const char* operator()(const GroundCommand&) const { return "ground_command"; }
  };
  return std::visit(Visitor{}, message);
}

}  // namespace convoy::fleet
