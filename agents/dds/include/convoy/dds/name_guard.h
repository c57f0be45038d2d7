#pragma once
// One name, one process per domain. Started twice on one machine and domain, a fleet has two
// vehicles (or sim servers) of each name answering, and both runs go wrong without a word.
// Every participant announces when it started (property convoy.start_ns); of two live
// participants with one name the younger yields: it sees the older one's announcement and
// refuses to go on, the older one never yields to it.

#include <array>
#include <cstdint>
#include <map>
#include <mutex>
#include <optional>
#include <string>

#include "convoy/dds/forwarding_listener.h"

namespace convoy::dds {

/// The participant property announcing its start (wall clock, ns since the epoch).
inline constexpr const char* kStartProperty = "convoy.start_ns";

struct NameClaim {
  std::string name;
  std::int64_t start_ns = 0;
  std::array<std::uint8_t, 12> prefix{};  ///< GUID prefix: breaks a tie of start times
};

/// Whether `self` must give up its name to `other`: the same name, and `other` started first
/// (on a tie, the lower GUID prefix keeps it). Pure.
bool yields_to(const NameClaim& self, const NameClaim& other);

/// Records the remote participants that claim this participant's name, and forwards every
/// callback to `next` (may be null). Thread-safe.
class NameGuard final : public ForwardingListener {
 public:
  using ForwardingListener::ForwardingListener;

  /// This participant's own claim, once it exists (its GUID is known after creation).
  void set_self(const NameClaim& self);
  /// The live remote claim this participant must yield to, if any.
  std::optional<NameClaim> conflict() const;

  void on_participant_discovery(eprosima::fastdds::dds::DomainParticipant* participant,
                                eprosima::fastrtps::rtps::ParticipantDiscoveryInfo&& info) override;

 private:
  mutable std::mutex mutex_;
  std::optional<NameClaim> self_;
  std::map<std::array<std::uint8_t, 12>, NameClaim> others_;  ///< every remote claim heard
};

}  // namespace convoy::dds
