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

const char* to_string(Role role) {
  switch (role) {
    case Role::kIdle: return "idle";
    case Role::kLeader: return "leader";
    case Role::kFollower: return "follower";
    case Role::kReturning: return "returning";
  }
  return "unknown";
}

std::optional<Role> role_from_string(const std::string& text) {
  for (Role r : {Role::kIdle, Role::kLeader, Role::kFollower, Role::kReturning}) {
    if (text == to_string(r)) return r;
  }
  return std::nullopt;
}

const char* to_string(Activity activity) {
  switch (activity) {
    case Activity::kIdle: return "idle";
    case Activity::kLeading: return "leading";
    case Activity::kJoining: return "joining";
    case Activity::kConvoying: return "convoying";
    case Activity::kReturning: return "returning";
    case Activity::kHome: return "home";
  }
  return "unknown";
}

const char* to_string(GroundCommandKind kind) {
  switch (kind) {
    case GroundCommandKind::kHalt: return "halt";
    case GroundCommandKind::kResume: return "resume";
    case GroundCommandKind::kReturn: return "return";
  }
  return "unknown";
}

std::optional<Activity> activity_from_string(const std::string& text) {
  for (Activity a : {Activity::kIdle, Activity::kLeading, Activity::kJoining, Activity::kConvoying,
                     Activity::kReturning, Activity::kHome}) {
    if (text == to_string(a)) return a;
  }
  return std::nullopt;
}

std::optional<GroundCommandKind> command_kind_from_string(const std::string& text) {
  for (GroundCommandKind k :
       {GroundCommandKind::kHalt, GroundCommandKind::kResume, GroundCommandKind::kReturn}) {
    if (text == to_string(k)) return k;
  }
  return std::nullopt;
}

}  // namespace convoy::fleet
