#pragma once
// Fast DDS as Debian builds it (FASTDDS_STATISTICS on) ends every RTPS datagram with a 60-byte
// statistics submessage (id 0x80) that only its statistics module reads: a third of a node
// report's datagram. On a narrow radio that is bandwidth for nothing, so a participant whose
// profile sets the property `convoy.trim_statistics` to "true" sends its datagrams without it.
// A receiver reads the datagram the same either way (the submessage is optional).

#include <cstddef>
#include <cstdint>
#include <vector>

namespace eprosima::fastdds::dds {
class DomainParticipantQos;
}

namespace convoy::dds {

/// The participant profile property that turns trimming on.
inline constexpr const char* kTrimStatisticsProperty = "convoy.trim_statistics";

/// The length of `data` to send: `size` less a trailing statistics submessage, if the datagram
/// is an RTPS message whose submessages end exactly with one; else `size` unchanged (pure).
std::size_t trimmed_size(const std::uint8_t* data, std::size_t size);

/// The datagram to send for `data`: trimmed (trimmed_size), then padded with 4-byte PAD
/// submessages while the byte 60 from its end is 0x80. Fast DDS's UDP transport looks there
/// for the statistics submessage it fills in on send, and would overwrite the end of a real
/// submessage that happened to carry 0x80 at that place (pure; `out` is replaced).
void datagram_to_send(const std::uint8_t* data, std::size_t size, std::vector<std::uint8_t>& out);

/// If `qos` has the property set to "true", wraps each of its user transports so that what
/// it sends is trimmed. Returns whether it did. Call after any other transport decorator
/// (the emulated network then sees what would go on air).
bool install_statistics_trim(eprosima::fastdds::dds::DomainParticipantQos& qos);

}  // namespace convoy::dds
