#include "convoy/dds/dds_options.h"

#include <CLI/CLI.hpp>

namespace convoy::dds {

void add_dds_options(CLI::App& app, DdsOptions& o) {
  // The environment's values go through the same parsing and checks as the options'.
  app.add_option("--qos", o.qos_file,
                 "Fast DDS XML profile file (default: $FASTDDS_DEFAULT_PROFILES_FILE, "
                 "$FASTRTPS_DEFAULT_PROFILES_FILE, then qos/convoy_qos.xml)");
  app.add_option("--qos-set", o.qos_set, "profile set overriding some roles, e.g. lossy_radio")
      ->capture_default_str()
      ->envname("CONVOY_QOS_SET");
  app.add_option("--participant-profile", o.participant_profile,
                 "participant profile: convoy_participant, convoy_participant_udp, "
                 "convoy_participant_discovery_client")
      ->capture_default_str()
      ->envname("CONVOY_PARTICIPANT_PROFILE");
  app.add_option("--domain", o.domain, "fleet DDS domain; the vehicle bus is domain + 1")
      ->capture_default_str()
      ->envname("CONVOY_DOMAIN")
      ->check(CLI::Range(0, 231));
  app.add_option("--network-scenario", o.network_scenario,
                 "degrade the fleet network in-process as this scenario file says "
                 "(missions/network/*.pbtxt); never the vehicle bus")
      ->envname("CONVOY_NETWORK_SCENARIO")
      ->check(CLI::ExistingFile);
  app.add_option("--secure", o.secure_keystore,
                 "run with DDS-Security from this keystore (scripts/make-keystore)")
      ->envname("CONVOY_SECURE");
  app.add_option("--identity", o.identity,
                 "this process's enclave in the --secure keystore (default: its own name)");
}

}  // namespace convoy::dds
