#pragma once
// Sanitising of received fleet samples (pure). Every adapter (the in-memory bus's users, the
// DDS fleet port, the ground station) runs each received sample through sanitize() and drops
// the ones it rejects: malformed names, non-finite numbers and values out of any sane range.
// This checks form, not origin: a well-formed forged sample passes.

#include <cstdint>
#include <string>

#include "convoy/fleet/messages.h"

namespace convoy::fleet {

/// Coordinates (m) beyond this from the origin are rejected as out of range.
inline constexpr double kMaxCoordinateM = 1e6;

/// Counts of received samples dropped by sanitising, by reason.
struct RejectCounters {
  std::uint64_t non_finite = 0;
  std::uint64_t out_of_range = 0;
  std::uint64_t bad_name = 0;
  std::uint64_t total() const { return non_finite + out_of_range + bad_name; }
};

/// [A-Za-z0-9_-]{1,64}.
bool valid_vehicle_name(const std::string& name);

/// False for a sample that must be dropped; then the matching counter is bumped.
bool sanitize(const FleetMessage& message, RejectCounters& counters);

}  // namespace convoy::fleet
