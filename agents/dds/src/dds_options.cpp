#include "convoy/dds/dds_options.h"

#include <cstdlib>

#include <CLI/CLI.hpp>

namespace convoy::dds {

void add_dds_options(CLI::App& app, DdsOptions& o) {
  if (const char* v = std::getenv("CONVOY_QOS_SET")) o.qos_set = v;
  if (const char* v = std::getenv("CONVOY_PARTICIPANT_PROFILE")) o.participant_profile = v;
  if (const char* v = std::getenv("CONVOY_DOMAIN")) o.domain = std::atoi(v);
  app.add_option("--qos", o.qos_file,
                 "Fast DDS XML profile file (default: $FASTDDS_DEFAULT_PROFILES_FILE, "
                 "$FASTRTPS_DEFAULT_PROFILES_FILE, then qos/convoy_qos.xml)");
  app.add_option("--qos-set", o.qos_set, "profile set overriding some roles, e.g. lossy_radio")
      ->capture_default_str();
  app.add_option("--participant-profile", o.participant_profile,
                 "participant profile: convoy_participant, convoy_participant_udp, "
                 "convoy_participant_discovery_client")
      ->capture_default_str();
  app.add_option("--domain", o.domain, "fleet DDS domain; the vehicle bus is domain + 1")
      ->capture_default_str()
      ->check(CLI::Range(0, 231));
}

}  // namespace convoy::dds
