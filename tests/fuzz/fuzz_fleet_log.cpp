// Fuzz target: the fleet-log reader (parse_log) and the report over what it read. A log
// either reads or is refused with a runtime_error naming the record; a torn last record is
// flagged, never fatal; the report over any log that reads either runs or says there is no
// node report.

#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>

#include "convoy/gs/fleet_log.h"
#include "convoy/gs/log_report.h"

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
  return 0;
}
