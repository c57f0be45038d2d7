#pragma once
// Topic names and QoS roles of the two networks. A role names the writer/reader profiles in
// the QoS file ("<role>_writer", "<role>_reader").

#include <string>
#include <vector>

namespace convoy::dds {

// Fleet network.
inline constexpr const char* kTrajectoryPointTopic = "convoy/trajectory_point";
inline constexpr const char* kNeighbourErrorTopic = "convoy/neighbour_error";
inline constexpr const char* kNodeReportTopic = "convoy/node_report";
inline constexpr const char* kTaskTopic = "convoy/task";
inline constexpr const char* kBidTopic = "convoy/bid";
inline constexpr const char* kConvoyStatusTopic = "convoy/status";
inline constexpr const char* kGroundCommandTopic = "convoy/ground_command";
// Both networks: the one clock.
inline constexpr const char* kSimClockTopic = "sim/clock";

// Vehicle bus: one topic per hull, as each boat has its own frontseat link.
inline std::string navigation_topic(const std::string& vehicle) {
  return "vehicle/" + vehicle + "/navigation";
}
inline std::string thruster_command_topic(const std::string& vehicle) {
  return "vehicle/" + vehicle + "/thruster_command";
}

inline constexpr const char* kRoleTrajectoryPoint = "trajectory_point";
inline constexpr const char* kRoleNeighbourError = "neighbour_error";
inline constexpr const char* kRoleNodeReport = "node_report";
inline constexpr const char* kRoleTask = "task";
inline constexpr const char* kRoleBid = "bid";
inline constexpr const char* kRoleConvoyStatus = "convoy_status";
inline constexpr const char* kRoleGroundCommand = "ground_command";
inline constexpr const char* kRoleNavigation = "navigation";
inline constexpr const char* kRoleThrusterCommand = "thruster_command";
inline constexpr const char* kRoleSimClock = "sim_clock";

/// Every role, for checks that a QoS file is complete.
inline std::vector<std::string> all_roles() {
  return {kRoleTrajectoryPoint,
          kRoleNeighbourError,
          kRoleNodeReport,
          kRoleTask,
          kRoleBid,
          kRoleConvoyStatus,
          kRoleGroundCommand,
          kRoleNavigation,
          kRoleThrusterCommand,
          kRoleSimClock};
}

}  // namespace convoy::dds
