// Fuzz target: the network-scenario loader (parse_scenario). Any input either loads or is
// refused with a ConfigError; nothing else may escape, crash or hang.

#include <cstddef>
#include <cstdint>
#include <string>

#include "convoy/common/validation.h"
#include "convoy/network/scenario_loader.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    (void)convoy::network::parse_scenario(text, "fuzz.pbtxt");
  } catch (const convoy::ConfigError&) {
  }
  return 0;
}
