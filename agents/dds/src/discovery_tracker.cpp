#include "convoy/dds/discovery_tracker.h"

#include <fastdds/rtps/participant/ParticipantDiscoveryInfo.h>
#include <fastdds/rtps/reader/ReaderDiscoveryInfo.h>
#include <sstream>

namespace convoy::dds {

namespace {

template <class T>
std::string printed(const T& value) {
  std::ostringstream s;
  s << value;
  return s.str();
}

}  // namespace

void DiscoveryTracker::on_participant_discovery(
    eprosima::fastdds::dds::DomainParticipant* /*participant*/,
    eprosima::fastrtps::rtps::ParticipantDiscoveryInfo&& info) {
  using Status = eprosima::fastrtps::rtps::ParticipantDiscoveryInfo;
  const Prefix prefix = printed(info.info.m_guid.guidPrefix);
  std::lock_guard<std::mutex> lock(mutex_);
  if (info.status == Status::DISCOVERED_PARTICIPANT ||
      info.status == Status::CHANGED_QOS_PARTICIPANT) {
    names_[prefix] = info.info.m_participantName.to_string();
    return;
  }
  names_.erase(prefix);  // removed or dropped: its readers go with it
  for (auto it = reader_owner_.begin(); it != reader_owner_.end();) {
    if (it->second == prefix) {
      reader_topic_.erase(it->first);
      it = reader_owner_.erase(it);
    } else {
      ++it;
    }
  }
}

void DiscoveryTracker::on_subscriber_discovery(
    eprosima::fastdds::dds::DomainParticipant* /*participant*/,
    eprosima::fastrtps::rtps::ReaderDiscoveryInfo&& info) {
  using Status = eprosima::fastrtps::rtps::ReaderDiscoveryInfo;
  const std::string guid = printed(info.info.guid());
  std::lock_guard<std::mutex> lock(mutex_);
  if (info.status == Status::REMOVED_READER) {
    reader_topic_.erase(guid);
    reader_owner_.erase(guid);
    return;
  }
  reader_topic_[guid] = info.info.topicName().to_string();
  reader_owner_[guid] = printed(info.info.guid().guidPrefix);
}

std::multiset<std::string> DiscoveryTracker::participant_names() const {
  std::lock_guard<std::mutex> lock(mutex_);
  std::multiset<std::string> out;
  for (const auto& [prefix, name] : names_) out.insert(name);
  return out;
}

std::set<std::string> DiscoveryTracker::participants_reading(const std::string& topic) const {
  std::lock_guard<std::mutex> lock(mutex_);
  std::set<std::string> out;
  for (const auto& [guid, t] : reader_topic_) {
    if (t != topic) continue;
    const auto owner = reader_owner_.find(guid);
    if (owner == reader_owner_.end()) continue;
    const auto name = names_.find(owner->second);
    if (name != names_.end()) out.insert(name->second);
  }
  return out;
}

}  // namespace convoy::dds
