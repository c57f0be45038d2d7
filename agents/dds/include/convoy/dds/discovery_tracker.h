#pragma once
// Which remote participants (by name) have a reader on which topic, from DDS discovery. The
// ground station uses it to post a task only once every vehicle's task reader is known to its
// own task writer: a vehicle still being discovered would miss the auction's bid window.
// Install it as the participant's listener at creation (Participant's `listener`), so that no
// discovery event is missed. Thread-safe: Fast DDS calls it from its own threads.

#include <fastdds/dds/domain/DomainParticipantListener.hpp>
#include <map>
#include <mutex>
#include <set>
#include <string>

namespace convoy::dds {

class DiscoveryTracker : public eprosima::fastdds::dds::DomainParticipantListener {
 public:
  void on_participant_discovery(eprosima::fastdds::dds::DomainParticipant* participant,
                                eprosima::fastrtps::rtps::ParticipantDiscoveryInfo&& info) override;
  void on_subscriber_discovery(eprosima::fastdds::dds::DomainParticipant* participant,
                               eprosima::fastrtps::rtps::ReaderDiscoveryInfo&& info) override;

  /// Names of the remote participants with at least one reader on `topic` now.
  std::set<std::string> participants_reading(const std::string& topic) const;
  /// Names of every remote participant alive now (as they name themselves: unchecked).
  std::multiset<std::string> participant_names() const;

 private:
  using Prefix = std::string;  // a participant's GUID prefix, printed
  mutable std::mutex mutex_;
  std::map<Prefix, std::string> names_;
  std::map<std::string, std::string> reader_topic_;  // reader GUID -> topic
  std::map<std::string, Prefix> reader_owner_;       // reader GUID -> its participant
};

}  // namespace convoy::dds
