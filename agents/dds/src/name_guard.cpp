#include "convoy/dds/name_guard.h"

#include <algorithm>
#include <charconv>

namespace convoy::dds {

namespace rtps = eprosima::fastrtps::rtps;
namespace fdds = eprosima::fastdds::dds;

bool yields_to(const NameClaim& self, const NameClaim& other) {
  if (self.name != other.name || self.prefix == other.prefix) return false;
  if (other.start_ns != self.start_ns) return other.start_ns < self.start_ns;
  return other.prefix < self.prefix;
}

void NameGuard::set_self(const NameClaim& self) {
  std::lock_guard<std::mutex> lock(mutex_);
  self_ = self;
}

std::optional<NameClaim> NameGuard::conflict() const {
  std::lock_guard<std::mutex> lock(mutex_);
  if (!self_) return std::nullopt;
  for (const auto& [prefix, other] : others_) {
    if (yields_to(*self_, other)) return other;
  }
  return std::nullopt;
}

void NameGuard::on_participant_discovery(fdds::DomainParticipant* participant,
                                         rtps::ParticipantDiscoveryInfo&& info) {
  using Status = rtps::ParticipantDiscoveryInfo;
  std::array<std::uint8_t, 12> prefix{};
  std::copy(std::begin(info.info.m_guid.guidPrefix.value),
            std::end(info.info.m_guid.guidPrefix.value), prefix.begin());
  if (info.status == Status::DISCOVERED_PARTICIPANT ||
      info.status == Status::CHANGED_QOS_PARTICIPANT) {
    // From the network: a start that does not parse never wins the name.
    std::int64_t start_ns = INT64_MAX;
    for (auto it = info.info.m_properties.begin(); it != info.info.m_properties.end(); ++it) {
      if (it->first() != kStartProperty) continue;
      const std::string value = it->second();
      std::int64_t v = 0;
      const auto [end, ec] = std::from_chars(value.data(), value.data() + value.size(), v);
      if (ec == std::errc() && end == value.data() + value.size() && v > 0) start_ns = v;
    }
    std::lock_guard<std::mutex> lock(mutex_);
    others_[prefix] = NameClaim{info.info.m_participantName.to_string(), start_ns, prefix};
  } else {
    std::lock_guard<std::mutex> lock(mutex_);
    others_.erase(prefix);  // removed or dropped: gone
  }
  ForwardingListener::on_participant_discovery(participant, std::move(info));
}

}  // namespace convoy::dds
