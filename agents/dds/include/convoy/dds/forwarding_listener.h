#pragma once
// A participant listener that passes every discovery callback on to the next one (may be
// null). Participant chains such listeners in front of the caller's (the name guard, the
// identity registry, the network emulation): each learns what it needs from discovery, and
// the caller's still hears all of it. A subclass overrides a callback and ends by calling
// this class's.

#include <utility>

#include <fastdds/dds/domain/DomainParticipantListener.hpp>

namespace convoy::dds {

class ForwardingListener : public eprosima::fastdds::dds::DomainParticipantListener {
 public:
  explicit ForwardingListener(eprosima::fastdds::dds::DomainParticipantListener* next)
      : next_(next) {}

  void on_participant_discovery(
      eprosima::fastdds::dds::DomainParticipant* participant,
      eprosima::fastrtps::rtps::ParticipantDiscoveryInfo&& info) override {
    if (next_ != nullptr) next_->on_participant_discovery(participant, std::move(info));
  }
  void on_subscriber_discovery(eprosima::fastdds::dds::DomainParticipant* participant,
                               eprosima::fastrtps::rtps::ReaderDiscoveryInfo&& info) override {
    if (next_ != nullptr) next_->on_subscriber_discovery(participant, std::move(info));
  }
  void on_publisher_discovery(eprosima::fastdds::dds::DomainParticipant* participant,
                              eprosima::fastrtps::rtps::WriterDiscoveryInfo&& info) override {
    if (next_ != nullptr) next_->on_publisher_discovery(participant, std::move(info));
  }

 private:
  eprosima::fastdds::dds::DomainParticipantListener* next_;
};

}  // namespace convoy::dds
