#pragma once
// The DDS settings every executable takes on its command line: which QoS profile file and
// profile set, which participant profile, and which domains. The fleet network is domain D and
// the vehicle bus domain D + 1, so a test can degrade one without touching the other.

#include <string>
#include <vector>

namespace CLI {
class App;
}

namespace convoy::dds {

struct DdsOptions {
  std::string qos_file;  ///< empty: FASTDDS_DEFAULT_PROFILES_FILE, FASTRTPS_..., then qos/
  std::string qos_set;   ///< profile set overriding some roles, e.g. "lossy_radio"; empty: none
  std::string participant_profile = "convoy_participant";
  int domain = 0;  ///< fleet domain; the vehicle bus is domain + 1
  /// Network scenario file degrading the fleet participant in-process (network_emulation.h);
  /// empty: off.
  std::string network_scenario;
  /// The fleet's vehicle names, set by each executable from its mission: a participant with
  /// static discovery (static_discovery.h) can match only the participants it knows of.
  std::vector<std::string> fleet_vehicles;
  /// DDS-Security keystore (scripts/make-keystore, security.h); empty: unsecured.
  std::string secure_keystore;
  /// This process's enclave in the keystore; each executable defaults it to its own name
  /// (the vehicle's, "sim_server", "ground_station") with default_identity().
  std::string identity;

  void default_identity(const std::string& name) {
    if (identity.empty()) identity = name;
  }

  int fleet_domain() const { return domain; }
  int bus_domain() const { return domain + 1; }
  /// Throws convoy::ConfigError naming the option and value.
  void validate() const;
};

/// Adds --qos, --qos-set, --participant-profile, --domain, --network-scenario, --secure and
/// --identity to app. Defaults come from the environment when set: CONVOY_QOS_SET,
/// CONVOY_PARTICIPANT_PROFILE, CONVOY_DOMAIN, CONVOY_NETWORK_SCENARIO, CONVOY_SECURE.
void add_dds_options(CLI::App& app, DdsOptions& options);

}  // namespace convoy::dds
