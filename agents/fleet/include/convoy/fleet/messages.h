#pragma once
// Fleet messages as the core sees them: plain structs, converted to and from the wire (IDL
// types) at the DDS adapter, or passed as they are by the in-memory bus. Times are sim seconds.

#include <cstdint>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "convoy/common/point2.h"

namespace convoy::fleet {

/// A point of the leader's trajectory with the leader's state when it was seeded, relayed
/// sender -> recipient down the convoy (paper section III.C).
struct TrajectoryPoint {
  std::string sender;
  std::string recipient;
  std::uint32_t convoy_id = 0;
  std::uint64_t seq = 0;  ///< seeding order, assigned by the leader
  double x_m = 0.0;
  double y_m = 0.0;
  double seed_time_s = 0.0;
  double speed_mps = 0.0;
  double heading_deg = 0.0;
  double turn_rate_degps = 0.0;
};

/// A follower's errors for partial state coupling (Eq. 3/4).
struct NeighbourError {
  std::string vehicle;
  int rank = 0;  ///< k: 1 for the first follower
  double range_error_m = 0.0;
  double speed_error_mps = 0.0;
  double stamp_s = 0.0;
};

/// A vehicle's role in the convoy, as it reports it.
enum class Role {
  kIdle,       ///< no task: all-stop
  kLeader,     ///< drives the route
  kFollower,   ///< has a place in the convoy
  kReturning,  ///< left the convoy on a return command
};
const char* to_string(Role role);
/// The role named by to_string() ("idle", "leader", "follower", "returning"), if any.
std::optional<Role> role_from_string(const std::string& text);

struct NodeReport {
  std::string vehicle;
  double x_m = 0.0;
  double y_m = 0.0;
  double heading_deg = 0.0;
  double speed_mps = 0.0;
  double stamp_s = 0.0;
  Role role = Role::kIdle;
};

enum class TaskKind { kWaypoint, kConvoy };

/// A task to auction. Waypoint: the circuit to drive. Convoy: "follow <target>", with the
/// convoy ordered so far in `chain` (leader first); vehicles in the chain do not bid.
struct Task {
  std::uint32_t task_id = 0;
  TaskKind kind = TaskKind::kWaypoint;
  std::string issuer;
  double posted_s = 0.0;  ///< bids close at posted_s + bid window, the same for everyone
  std::vector<Point2> points;
  int laps = 1;
  double speed_mps = 1.2;
  std::string target;
  double target_x_m = 0.0;
  double target_y_m = 0.0;
  std::vector<std::string> chain;
};

struct Bid {
  std::uint32_t task_id = 0;
  std::string bidder;
  double cost_m = 0.0;
  double stamp_s = 0.0;
};

/// What a vehicle is doing, as its status tells the ground station.
enum class Activity {
  kIdle,       ///< no task: all-stop
  kLeading,    ///< drives the route
  kJoining,    ///< assigned a place, not yet on its target's trail
  kConvoying,  ///< on its target's trail
  kReturning,  ///< left the convoy on a return command, driving home
  kHome,       ///< at its home point, holding there
};
const char* to_string(Activity activity);
/// The activity named by to_string(), if any.
std::optional<Activity> activity_from_string(const std::string& text);

/// What one vehicle says about its convoy state (ground station status and logs).
struct ConvoyStatus {
  std::string vehicle;
  Role role = Role::kIdle;
  std::string target;
  int rank = 0;
  int queue_length = 0;
  double range_error_m = 0.0;
  double speed_error_mps = 0.0;
  double desired_speed_mps = 0.0;
  double desired_heading_deg = 0.0;
  bool in_range = false;   ///< a convoying follower within the in-range tolerance of r_d
  std::string behaviours;  ///< "name:state,..." of the helm's behaviours
  double stamp_s = 0.0;
  int peers_heard = 0;  ///< other vehicles whose node reports this one hears (fleet readiness)
  Activity activity = Activity::kIdle;
  bool halted = false;                ///< holding on a halt command
  std::uint32_t last_command_id = 0;  ///< the last ground command this vehicle applied (0: none)
  bool route_complete = false;        ///< a leader that has driven its whole route
};

enum class GroundCommandKind {
  kHalt,    ///< all-stop where it is, keeping its place in the convoy
  kResume,  ///< go on after a halt
  kReturn,  ///< leave the convoy and drive to its home point, then hold there
};
const char* to_string(GroundCommandKind kind);
/// The kind named by to_string() ("halt", "resume", "return"), if any.
std::optional<GroundCommandKind> command_kind_from_string(const std::string& text);

/// An operator's command. Every vehicle hears it; it applies to `vehicle`, or to every vehicle
/// when that is empty. The issuer picks a non-zero command_id per command (a re-sent copy keeps
/// it) and each vehicle that applied it says so in its status (last_command_id).
struct GroundCommand {
  GroundCommandKind kind = GroundCommandKind::kHalt;
  double stamp_s = 0.0;
  std::uint32_t command_id = 0;
  std::string vehicle;  ///< empty: every vehicle
  /// True when the command applies to vehicle `name`.
  bool applies_to(const std::string& name) const { return vehicle.empty() || vehicle == name; }
};

using FleetMessage = std::variant<TrajectoryPoint, NeighbourError, NodeReport, Task, Bid,
                                  ConvoyStatus, GroundCommand>;

/// Name of the message's kind ("trajectory_point", ...), for counters and logs.
const char* kind_name(const FleetMessage& message);

}  // namespace convoy::fleet
