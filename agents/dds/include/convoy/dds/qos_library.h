#pragma once
// The Fast DDS XML profile file, loaded once per process before any participant exists (Fast
// DDS reads a profile file named in the environment only at the first participant, and one
// bad element makes it reject the whole file, so the file is loaded explicitly and every
// profile this process will use is checked up front).
//
// Profiles are named "<role>_writer" / "<role>_reader" (roles in topics.h); with a profile set
// S, "S.<role>_writer" is used where the file has it, and "S.<participant profile>" for the
// fleet participant (a narrow radio changes its transport and timing, never the vehicle bus's).
// Every failure is a ConfigError naming the file and the profile.

#include <optional>
#include <string>
#include <vector>

#include "convoy/dds/dds_options.h"
#include "convoy/dds/security.h"

namespace convoy::dds {

class QosLibrary {
 public:
  /// Resolves the file (--qos, else FASTDDS_DEFAULT_PROFILES_FILE, else
  /// FASTRTPS_DEFAULT_PROFILES_FILE, else qos/convoy_qos.xml beside the build), loads it, and
  /// checks the participant profile and the writer/reader profiles of `roles`.
  static QosLibrary load(const DdsOptions& options, const std::vector<std::string>& roles);

  const std::string& file() const { return file_; }
  /// The participant profile of the vehicle bus (and of anything not on the fleet network).
  const std::string& participant_profile() const { return participant_profile_; }
  /// The fleet participant's profile: the set's override of participant_profile() if the file
  /// has one, else participant_profile().
  const std::string& fleet_participant_profile() const { return fleet_participant_profile_; }
  /// The fleet's vehicle names (DdsOptions::fleet_vehicles).
  const std::vector<std::string>& fleet_vehicles() const { return fleet_vehicles_; }
  /// The checked enclave every participant of this process is secured with (--secure); none:
  /// unsecured.
  const std::optional<EnclaveFiles>& enclave() const { return enclave_; }
  std::string writer_profile(const std::string& role) const;
  std::string reader_profile(const std::string& role) const;

 private:
  std::string resolve(const std::string& role, const char* suffix) const;
  std::string file_;
  std::string set_;
  std::string participant_profile_;
  std::string fleet_participant_profile_;
  std::vector<std::string> fleet_vehicles_;
  std::optional<EnclaveFiles> enclave_;
};

/// The qos/convoy_qos.xml that ships with the project: next to build/bin (../../qos), in an
/// install (../qos), or in the source tree this was built from. Empty when none exists.
std::string default_qos_file();

}  // namespace convoy::dds
