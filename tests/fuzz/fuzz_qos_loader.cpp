// Fuzz target: the QoS profile file loader (QosLibrary::load), which hands the file to Fast
// DDS's XML parser and then checks every profile a process needs. Any input either loads or
// is refused with a ConfigError; nothing else may escape, crash or hang. The input goes
// through a file, as --qos gives it, each under a name of its own (the loader parses a file
// once per process), and Fast DDS forgets every profile after each.

#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <string>

#include <fastrtps/xmlparser/XMLProfileManager.h>
#include <fastdds/dds/log/Log.hpp>

#include "convoy/common/validation.h"
#include "convoy/dds/qos_library.h"
#include "convoy/dds/topics.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  // Fast DDS logs every element it rejects: thousands of lines a second, and slow.
  static const bool quiet = [] {
    eprosima::fastdds::dds::Log::ClearConsumers();
    return true;
  }();
  (void)quiet;
  static std::uint64_t n = 0;
  const std::string path =
      "/tmp/convoy_fuzz_qos_" + std::to_string(::getpid()) + "_" + std::to_string(n++) + ".xml";
  {
    std::ofstream out(path, std::ios::binary);
    out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  }
  convoy::dds::DdsOptions options;
  options.qos_file = path;
  // Half the inputs with a profile set, as --qos-set gives one.
  if (size > 0 && (data[0] & 1) != 0) options.qos_set = "lossy_radio";
  try {
    (void)convoy::dds::QosLibrary::load(options, convoy::dds::all_roles());
  } catch (const convoy::ConfigError&) {
  }
  std::remove(path.c_str());
  // Profiles are process-wide: each input starts from none, or every later one would stop at
  // "profile already exists".
  eprosima::fastrtps::xmlparser::XMLProfileManager::DeleteInstance();
  return 0;
}
