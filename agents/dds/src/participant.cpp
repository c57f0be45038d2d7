#include "convoy/dds/participant.h"

#include <algorithm>
#include <chrono>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <thread>

#include "convoy/dds/discovery_range.h"
#include "convoy/dds/network_emulation.h"
#include "convoy/dds/security.h"
#include "convoy/dds/static_discovery.h"
#include "convoy/dds/statistics_trim.h"

namespace convoy::dds {

using eprosima::fastrtps::types::ReturnCode_t;

Participant::Participant(const QosLibrary& qos, int domain_id, const std::string& name,
                         fdds::DomainParticipantListener* listener)
    : Participant(qos, qos.participant_profile(), domain_id, name, listener, nullptr) {}

Participant::Participant(const QosLibrary& qos, int domain_id, const std::string& name,
                         fdds::DomainParticipantListener* listener, NetworkEmulation* network)
    : Participant(qos, qos.fleet_participant_profile(), domain_id, name, listener, network) {}

Participant::Participant(const QosLibrary& qos, const std::string& profile, int domain_id,
                         const std::string& name, fdds::DomainParticipantListener* listener,
                         NetworkEmulation* network)
    : qos_(qos) {
  auto* factory = fdds::DomainParticipantFactory::get_instance();
  fdds::DomainParticipantQos pq;
  if (factory->get_participant_qos_from_profile(profile, pq) != ReturnCode_t::RETCODE_OK) {
    throw DdsError("dds: participant profile '" + profile + "' not found in " + qos.file());
  }
  pq.name(name);
  fit_discovery_range(pq, qos.fleet_vehicles().size());
  if (qos.enclave()) {
    check_handshake_fits(pq, *qos.enclave(), profile);
    install_security(pq, *qos.enclave());
    identities_ = std::make_unique<IdentityRegistry>(listener);
    listener = identities_.get();
  }
  const std::int64_t start_ns = std::chrono::duration_cast<std::chrono::nanoseconds>(
                                    std::chrono::system_clock::now().time_since_epoch())
                                    .count();
  pq.properties().properties().emplace_back(kStartProperty, std::to_string(start_ns), true);
  name_guard_ = std::make_unique<NameGuard>(listener);
  listener = name_guard_.get();
  if (network != nullptr) {
    network->install(pq);
    listener = network->listener(listener);
  }
  install_statistics_trim(pq);  // outermost: an emulated radio sees the trimmed datagrams
  auto& discovery = pq.wire_protocol().builtin.discovery_config;
  static_edp_ = discovery.use_STATIC_EndpointDiscoveryProtocol;
  if (static_edp_) {
    if (qos.fleet_vehicles().empty()) {
      throw DdsError("dds: participant profile '" + profile +
                     "' uses static discovery, which needs the fleet's vehicle names");
    }
    const std::vector<std::string> names = fleet_participant_names(qos.fleet_vehicles());
    const auto self = std::find(names.begin(), names.end(), name);
    if (self == names.end()) {
      throw DdsError("dds: participant '" + name +
                     "' is not one of the fleet's, which static discovery needs (profile '" +
                     profile + "')");
    }
    static_index_ = static_cast<int>(self - names.begin());
    discovery.static_edp_xml_config(
        ("data://" + static_edp_xml(names, fleet_endpoints(qos))).c_str());
  }
  // Discovery callbacks reach the listener whatever the mask; no entity status goes to it.
  participant_ = factory->create_participant(static_cast<fdds::DomainId_t>(domain_id), pq, listener,
                                             fdds::StatusMask::none());
  if (participant_ == nullptr) {
    throw DdsError("dds: cannot create participant '" + name + "' in domain " +
                   std::to_string(domain_id) + " with profile '" + profile + "' from " +
                   qos.file());
  }
  if (network != nullptr) network->learn_self(participant_->guid().guidPrefix);
  NameClaim self{name, start_ns, {}};
  std::copy(std::begin(participant_->guid().guidPrefix.value),
            std::end(participant_->guid().guidPrefix.value), self.prefix.begin());
  name_guard_->set_self(self);
  publisher_ = participant_->create_publisher(fdds::PUBLISHER_QOS_DEFAULT);
  subscriber_ = participant_->create_subscriber(fdds::SUBSCRIBER_QOS_DEFAULT);
  if (publisher_ == nullptr || subscriber_ == nullptr) {
    factory->delete_participant(participant_);
    throw DdsError("dds: cannot create the publisher/subscriber of '" + name + "'");
  }
}

Participant::~Participant() {
  if (participant_ == nullptr) return;
  participant_->set_listener(nullptr);
  participant_->delete_contained_entities();
  fdds::DomainParticipantFactory::get_instance()->delete_participant(participant_);
}

fdds::Topic* Participant::make_topic(const std::string& topic_name, const std::string& type_name,
                                     fdds::TypeSupport (*make_type)()) {
  const auto it = topics_.find(topic_name);
  if (it != topics_.end()) return it->second;
  if (participant_->find_type(type_name).empty()) {
    if (make_type().register_type(participant_) != ReturnCode_t::RETCODE_OK) {
      throw DdsError("dds: cannot register type " + type_name);
    }
  }
  fdds::Topic* t = participant_->create_topic(topic_name, type_name, fdds::TOPIC_QOS_DEFAULT);
  if (t == nullptr) throw DdsError("dds: cannot create topic " + topic_name);
  topics_[topic_name] = t;
  return t;
}

fdds::DataWriter* Participant::writer(fdds::Topic* topic, const std::string& role,
                                      fdds::DataWriterListener* listener,
                                      const fdds::StatusMask& mask) {
  const std::string profile = qos_.writer_profile(role);
  fdds::DataWriterQos q;
  if (publisher_->get_datawriter_qos_from_profile(profile, q) != ReturnCode_t::RETCODE_OK) {
    throw DdsError("dds: writer profile '" + profile + "' not found in " + qos_.file());
  }
  if (static_edp_)
    q.endpoint().user_defined_id =
        static_cast<std::int16_t>(endpoint_user_id(role, true, static_index_));
  fdds::DataWriter* w = publisher_->create_datawriter(topic, q, listener, mask);
  if (w == nullptr && qos_.enclave()) {
    throw DdsError("dds: not permitted to write " + topic->get_name() + " by " +
                   qos_.enclave()->permissions + " (or inconsistent QoS in profile '" + profile +
                   "')");
  }
  if (w == nullptr) {
    throw DdsError("dds: cannot create a writer on " + topic->get_name() + " with profile '" +
                   profile + "' from " + qos_.file() + " (inconsistent QoS?)");
  }
  return w;
}

fdds::DataReader* Participant::reader(fdds::Topic* topic, const std::string& role,
                                      fdds::DataReaderListener* listener,
                                      const fdds::StatusMask& mask) {
  const std::string profile = qos_.reader_profile(role);
  fdds::DataReaderQos q;
  if (subscriber_->get_datareader_qos_from_profile(profile, q) != ReturnCode_t::RETCODE_OK) {
    throw DdsError("dds: reader profile '" + profile + "' not found in " + qos_.file());
  }
  if (static_edp_)
    q.endpoint().user_defined_id =
        static_cast<std::int16_t>(endpoint_user_id(role, false, static_index_));
  fdds::DataReader* r = subscriber_->create_datareader(topic, q, listener, mask);
  if (r == nullptr && qos_.enclave()) {
    throw DdsError("dds: not permitted to read " + topic->get_name() + " by " +
                   qos_.enclave()->permissions + " (or inconsistent QoS in profile '" + profile +
                   "')");
  }
  if (r == nullptr) {
    throw DdsError("dds: cannot create a reader on " + topic->get_name() + " with profile '" +
                   profile + "' from " + qos_.file() + " (inconsistent QoS?)");
  }
  return r;
}

std::optional<WriterIdentity> Participant::writer_identity(const fdds::SampleInfo& info) const {
  if (!identities_) return std::nullopt;
  // The writer's handle is set for disposes too, whose sample identity may not be.
  eprosima::fastrtps::rtps::GUID_t writer;
  eprosima::fastrtps::rtps::iHandle2GUID(writer, info.publication_handle);
  return identities_->find(writer.guidPrefix);
}

bool Participant::is_own(const fdds::SampleInfo& info) const {
  return info.sample_identity.writer_guid().guidPrefix == participant_->guid().guidPrefix;
}

std::optional<NameClaim> Participant::await_name_claims() const {
  const auto& period = participant_->get_qos()
                           .wire_protocol()
                           .builtin.discovery_config.leaseDuration_announcementperiod;
  const double window_s = period.seconds + period.nanosec * 1e-9 + 0.5;
  const auto until = std::chrono::steady_clock::now() +
                     std::chrono::microseconds(static_cast<std::int64_t>(window_s * 1e6));
  while (std::chrono::steady_clock::now() < until) {
    if (auto conflict = name_conflict()) return conflict;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return name_conflict();
}

}  // namespace convoy::dds
