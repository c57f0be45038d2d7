#pragma once
// Conversions between the core's structs and the generated IDL types. Pure field copies: the
// checks on received values are the core's sanitising (agent/sanitize) and the sim server's.

#include <optional>
#include <string>

#include "convoy/common/nav_state.h"
#include "convoy/fleet/messages.h"
#include "convoy/frontseat/thrust_mixer.h"
#include "convoy_types.h"

namespace convoy::dds {

convoy_idl::TrajectoryPoint to_wire(const fleet::TrajectoryPoint& m);
convoy_idl::NeighbourError to_wire(const fleet::NeighbourError& m);
convoy_idl::NodeReport to_wire(const fleet::NodeReport& m);
convoy_idl::Task to_wire(const fleet::Task& m);
convoy_idl::Bid to_wire(const fleet::Bid& m);
convoy_idl::ConvoyStatus to_wire(const fleet::ConvoyStatus& m);
convoy_idl::GroundCommand to_wire(const fleet::GroundCommand& m, const std::string& issuer);

fleet::TrajectoryPoint from_wire(const convoy_idl::TrajectoryPoint& w);
fleet::NeighbourError from_wire(const convoy_idl::NeighbourError& w);
/// Empty for a role this build does not know (the receiver drops and counts it).
std::optional<fleet::NodeReport> from_wire(const convoy_idl::NodeReport& w);
/// Unknown enum values map to a kind the receiver's sanitising rejects (see fleet::Task).
fleet::Task from_wire(const convoy_idl::Task& w);
fleet::Bid from_wire(const convoy_idl::Bid& w);
/// Empty for a role or activity this build does not know (the receiver drops and counts it).
std::optional<fleet::ConvoyStatus> from_wire(const convoy_idl::ConvoyStatus& w);
/// Empty for a command kind this build does not know: never read as some other command.
std::optional<fleet::GroundCommand> from_wire(const convoy_idl::GroundCommand& w);

convoy_idl::NavigationState nav_to_wire(const std::string& vehicle, const NavState& nav,
                                        double course_over_ground_deg);
NavState nav_from_wire(const convoy_idl::NavigationState& w);

convoy_idl::ThrusterCommand thrust_to_wire(const std::string& vehicle,
                                           const frontseat::ThrusterPair& cmd, double stamp_s);

}  // namespace convoy::dds
