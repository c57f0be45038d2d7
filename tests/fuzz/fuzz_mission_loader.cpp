// Fuzz target: the mission text-format loader (parse_mission). Any input either loads or is
// refused with a MissionError; nothing else may escape, crash or hang.

#include <cstddef>
#include <cstdint>
#include <string>

#include "convoy/mission/mission_loader.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    (void)convoy::mission::parse_mission(text, "fuzz.pbtxt");
  } catch (const convoy::mission::MissionError&) {
  }
  return 0;
}
