// Fuzz target: the fleet-log reader (parse_log), then the report and the map's replay over
// what it read. A log either reads or is refused with a runtime_error naming the record; a torn
// last record is flagged, never fatal; the report and the replay over any log that reads either
// run in bounded time and memory or refuse it with a runtime_error.

#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>

#include "convoy/gs/fleet_log.h"
#include "convoy/gs/log_report.h"
#include "convoy/gs/map_frame.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string bytes(reinterpret_cast<const char*>(data), size);
  convoy::gs::FleetLog log;
  try {
    log = convoy::gs::parse_log(bytes, "fuzz.log");
  } catch (const std::runtime_error&) {
    return 0;
  }
  try {
    (void)convoy::gs::report_from_log(log);
  } catch (const std::runtime_error&) {
  }
  try {
    (void)convoy::gs::replay_frames(log, 0.5, 5.0);
  } catch (const std::runtime_error&) {
  }
  return 0;
}
