#pragma once
// Where the project's data files (missions, QoS profiles) are for a program that may run from
// any directory: next to the executable, not next to the caller.

#include <string>
#include <string_view>

namespace convoy {

/// The path of `relative` (e.g. "missions/stress_circuit.pbtxt"), looked up relative to the
/// running executable, first hit wins: in an installed tree (<exe>/../share/convoy-dds/), in the
/// source tree of a build tree (<exe>/../../, for build/bin/), beside it (<exe>/../); else
/// `relative` itself, so that the caller's "cannot open" names what was looked for. Never the
/// compiled-in source directory: an installed tree must run with no checkout.
std::string find_data_file(std::string_view relative);

}  // namespace convoy
