#pragma once
// One DDS participant with its publisher, subscriber, topics, writers and readers, all created
// from the QoS library's profiles and deleted together. Failures throw DdsError naming the
// topic and the profile, never return a null entity.

#include <map>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/DataReaderListener.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/topic/Topic.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>

#include "convoy/dds/guarded_type.h"
#include "convoy/dds/name_guard.h"
#include "convoy/dds/qos_library.h"
#include "convoy/dds/writer_identity.h"

namespace convoy::dds {
class NetworkEmulation;
}

namespace convoy::dds {

class DdsError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

namespace fdds = eprosima::fastdds::dds;

class Participant {
 public:
  /// Creates a participant in `domain_id` from the library's participant profile. `listener`
  /// (not owned; must outlive the participant) hears discovery from the first announcement.
  Participant(const QosLibrary& qos, int domain_id, const std::string& name,
              fdds::DomainParticipantListener* listener = nullptr);
  /// A participant on the fleet network of one host, from the library's fleet participant
  /// profile: with `network` (not owned, must outlive the participant; may be null) its
  /// transports are degraded as the scenario says.
  Participant(const QosLibrary& qos, int domain_id, const std::string& name,
              fdds::DomainParticipantListener* listener, NetworkEmulation* network);
  ~Participant();
  Participant(const Participant&) = delete;
  Participant& operator=(const Participant&) = delete;

  /// The topic `topic_name` of the generated type PubSub (registered on first use, guarded:
  /// guarded_type.h).
  template <class PubSub>
  fdds::Topic* topic(const std::string& topic_name) {
    PubSub probe;
    return make_topic(topic_name, probe.getName(),
                      [] { return fdds::TypeSupport(new GuardedPubSub<PubSub>()); });
  }

  fdds::DataWriter* writer(fdds::Topic* topic, const std::string& role,
                           fdds::DataWriterListener* listener = nullptr,
                           const fdds::StatusMask& mask = fdds::StatusMask::none());
  fdds::DataReader* reader(fdds::Topic* topic, const std::string& role,
                           fdds::DataReaderListener* listener = nullptr,
                           const fdds::StatusMask& mask = fdds::StatusMask::none());

  /// True for samples this participant wrote itself (DDS delivers them to its own readers).
  bool is_own(const fdds::SampleInfo& info) const;

  /// A live participant of this one's name that started earlier (name_guard.h): this one
  /// should not go on. None so far.
  std::optional<NameClaim> name_conflict() const { return name_guard_->conflict(); }
  /// Waits (wall clock) one announcement period of this participant's discovery and half a
  /// second more, so that every live participant of this name has been heard, and returns the
  /// conflict if there is one (sooner, as soon as it shows). Fast DDS 2.9 does not answer a
  /// new participant at once: measured here, it hears an older one after 3 ms or after up to
  /// one period. A process that writes under its name calls this before it creates its
  /// writers: one sample from a second process of that name would make its peers take the
  /// first for restarted.
  std::optional<NameClaim> await_name_claims() const;

  /// Secured (QosLibrary::enclave()): every remote participant was authenticated.
  bool secured() const { return identities_ != nullptr; }
  /// Secured: the authenticated identity of the participant that wrote `info`'s sample
  /// (writer_identity.h); none if it is not known, or unsecured.
  std::optional<WriterIdentity> writer_identity(const fdds::SampleInfo& info) const;

  fdds::DomainParticipant* get() const { return participant_; }
  const QosLibrary& qos() const { return qos_; }

 private:
  Participant(const QosLibrary& qos, const std::string& profile, int domain_id,
              const std::string& name, fdds::DomainParticipantListener* listener,
              NetworkEmulation* network);
  fdds::Topic* make_topic(const std::string& topic_name, const std::string& type_name,
                          fdds::TypeSupport (*make_type)());

  const QosLibrary& qos_;
  fdds::DomainParticipant* participant_ = nullptr;
  fdds::Publisher* publisher_ = nullptr;
  fdds::Subscriber* subscriber_ = nullptr;
  std::map<std::string, fdds::Topic*> topics_;
  std::unique_ptr<IdentityRegistry> identities_;  ///< secured only
  std::unique_ptr<NameGuard> name_guard_;
  bool static_edp_ = false;  ///< endpoints are numbered by role (static_discovery.h)
  int static_index_ = 0;     ///< this participant's place in the fleet's names
};

/// Takes every sample waiting in `reader` (valid data only, own samples skipped when `self` is
/// given); `infos`, when given, receives the matching SampleInfo of each.
template <class T>
std::vector<T> take_all(fdds::DataReader* reader, const Participant* self = nullptr,
                        std::vector<fdds::SampleInfo>* infos = nullptr) {
  std::vector<T> out;
  T sample;
  fdds::SampleInfo info;
  while (reader->take_next_sample(&sample, &info) ==
         eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK) {
    if (!info.valid_data) continue;
    if (self != nullptr && self->is_own(info)) continue;
    out.push_back(sample);
    if (infos != nullptr) infos->push_back(info);
  }
  return out;
}

}  // namespace convoy::dds
