#pragma once
// Where the project's data files (missions, QoS profiles) are for a program that may run from
// any directory: next to the executable, not next to the caller.

#include <string>
#include <string_view>

namespace convoy {

/// The path of `relative` (e.g. "missions/stress_circuit.pbtxt"), looked up, first hit wins:
/// beside the build tree of the running executable (<exe>/../../), in an installed tree
/// (<exe>/../share/convoy-dds/), in the source tree this was built from; else `relative` itself,
/// so that the caller's "cannot open" names what was looked for.
std::string find_data_file(std::string_view relative);

}  // namespace convoy
