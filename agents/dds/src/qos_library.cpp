#include "convoy/dds/qos_library.h"

#include "convoy/common/data_files.h"

#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <mutex>
#include <set>

#include <fastrtps/attributes/ParticipantAttributes.h>
#include <fastrtps/attributes/PublisherAttributes.h>
#include <fastrtps/attributes/SubscriberAttributes.h>
#include <fastrtps/xmlparser/XMLProfileManager.h>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>

#include "convoy/common/validation.h"
#include "convoy/dds/security.h"
#include "convoy/dds/topics.h"

namespace convoy::dds {

namespace fs = std::filesystem;
using eprosima::fastrtps::xmlparser::XMLP_ret;
using eprosima::fastrtps::xmlparser::XMLProfileManager;

namespace {

bool participant_profile_exists(const std::string& name) {
  eprosima::fastrtps::ParticipantAttributes pa;
  return XMLProfileManager::fillParticipantAttributes(name, pa, false) == XMLP_ret::XML_OK;
}

bool writer_profile_exists(const std::string& name) {
  eprosima::fastrtps::PublisherAttributes a;
  return XMLProfileManager::fillPublisherAttributes(name, a, false) == XMLP_ret::XML_OK;
}

bool reader_profile_exists(const std::string& name) {
  eprosima::fastrtps::SubscriberAttributes a;
  return XMLProfileManager::fillSubscriberAttributes(name, a, false) == XMLP_ret::XML_OK;
}

// Fast DDS keeps loaded profiles for the life of the process, and loading a file twice is an
// error: remember what was loaded.
std::mutex g_mutex;
std::set<std::string> g_loaded;

}  // namespace

std::string default_qos_file() {
  const std::string path = find_data_file("qos/convoy_qos.xml");
  std::error_code ec;
  return fs::is_regular_file(path, ec) ? path : std::string();
}

void DdsOptions::validate() const {
  if (domain < 0 || domain > 231) fail_config("--domain", domain, "must be in [0, 231]");
  if (participant_profile.empty()) {
    throw ConfigError("--participant-profile: must not be empty");
  }
  if (!secure_keystore.empty() && identity.empty()) {
    throw ConfigError("--identity: must be given with --secure " + secure_keystore);
  }
}

QosLibrary QosLibrary::load(const DdsOptions& options, const std::vector<std::string>& roles) {
  options.validate();
  QosLibrary lib;
  lib.set_ = options.qos_set;
  lib.participant_profile_ = options.participant_profile;
  lib.fleet_vehicles_ = options.fleet_vehicles;
  if (!options.secure_keystore.empty()) {
    lib.enclave_ = enclave_files(options.secure_keystore, options.identity);
    check_enclave(*lib.enclave_);
  }
  std::string source = "--qos";
  lib.file_ = options.qos_file;
  for (const char* env : {"FASTDDS_DEFAULT_PROFILES_FILE", "FASTRTPS_DEFAULT_PROFILES_FILE"}) {
    const char* v = std::getenv(env);
    if (lib.file_.empty() && v != nullptr && *v != '\0') {
      lib.file_ = v;
      source = env;
    }
  }
  if (lib.file_.empty()) {
    lib.file_ = default_qos_file();
    source = "the default";
    if (lib.file_.empty()) {
      throw ConfigError(
          "qos: no profile file: give --qos FILE or set FASTDDS_DEFAULT_PROFILES_FILE");
    }
  }
  std::error_code ec;
  if (!fs::is_regular_file(lib.file_, ec)) {
    throw ConfigError("qos: profile file " + quote_value(lib.file_) + " (" + source +
                      ") does not exist or is not a file");
  }
  {
    std::lock_guard<std::mutex> lock(g_mutex);
    const std::string key = fs::weakly_canonical(lib.file_, ec).string();
    if (g_loaded.count(key) == 0) {
      // Take the file out of Fast DDS's own hands: it would load it again (and any
      // DEFAULT_FASTRTPS_PROFILES.xml in the working directory) at the first participant.
      ::unsetenv("FASTDDS_DEFAULT_PROFILES_FILE");
      ::unsetenv("FASTRTPS_DEFAULT_PROFILES_FILE");
      ::setenv("SKIP_DEFAULT_XML_FILE", "1", 1);
      auto* factory = eprosima::fastdds::dds::DomainParticipantFactory::get_instance();
      factory->load_profiles();
      if (factory->load_XML_profiles_file(lib.file_) !=
          eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK) {
        throw ConfigError("qos: cannot load profile file " + quote_value(lib.file_) +
                          ": not valid Fast DDS XML (the element it rejected is logged above)");
      }
      g_loaded.insert(key);
    }
  }
  if (!participant_profile_exists(lib.participant_profile_)) {
    throw ConfigError("qos: participant profile " + quote_value(lib.participant_profile_) +
                      " not found in " + lib.file_);
  }
  lib.fleet_participant_profile_ = lib.participant_profile_;
  const std::string fleet_in_set = lib.set_ + "." + lib.participant_profile_;
  const bool set_has_participant = !lib.set_.empty() && participant_profile_exists(fleet_in_set);
  if (set_has_participant) lib.fleet_participant_profile_ = fleet_in_set;
  for (const std::string& role : roles) {
    const std::string w = lib.writer_profile(role);
    const std::string r = lib.reader_profile(role);
    if (!writer_profile_exists(w)) {
      throw ConfigError("qos: writer profile " + quote_value(w) + " not found in " + lib.file_);
    }
    if (!reader_profile_exists(r)) {
      throw ConfigError("qos: reader profile " + quote_value(r) + " not found in " + lib.file_);
    }
  }
  if (!lib.set_.empty()) {  // a set overrides some role of some process: check them all
    bool any = set_has_participant;
    for (const std::string& role : all_roles()) {
      any |= lib.writer_profile(role) != role + "_writer" ||
             lib.reader_profile(role) != role + "_reader";
    }
    if (!any) {
      throw ConfigError("qos: profile set " + quote_value(lib.set_) + " has no profile in " +
                        lib.file_);
    }
  }
  return lib;
}

std::string QosLibrary::resolve(const std::string& role, const char* suffix) const {
  const std::string plain = role + suffix;
  if (set_.empty()) return plain;
  const std::string in_set = set_ + "." + plain;
  const bool writer = std::string(suffix) == "_writer";
  const bool exists = writer ? writer_profile_exists(in_set) : reader_profile_exists(in_set);
  return exists ? in_set : plain;
}

std::string QosLibrary::writer_profile(const std::string& role) const {
  return resolve(role, "_writer");
}

std::string QosLibrary::reader_profile(const std::string& role) const {
  return resolve(role, "_reader");
}

}  // namespace convoy::dds
