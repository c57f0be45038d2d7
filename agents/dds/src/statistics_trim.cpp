#include "convoy/dds/statistics_trim.h"

#include <fastdds/rtps/transport/ChainingTransport.h>
#include <fastdds/rtps/transport/ChainingTransportDescriptor.h>
#include <fastdds/dds/domain/qos/DomainParticipantQos.hpp>
#include <memory>
#include <string>

namespace convoy::dds {

namespace frtps = eprosima::fastdds::rtps;
namespace rtps = eprosima::fastrtps::rtps;

namespace {

constexpr std::size_t kRtpsHeaderBytes = 20;  // "RTPS", version, vendor, GUID prefix
constexpr std::size_t kSubmessageHeaderBytes = 4;
constexpr std::uint8_t kStatisticsSubmessage = 0x80;
constexpr std::uint8_t kLittleEndianFlag = 0x01;
constexpr std::uint8_t kPadSubmessage = 0x01;
constexpr std::size_t kStatisticsBytes = 60;  // what the UDP transport looks for at the end

class TrimTransportDescriptor final : public frtps::ChainingTransportDescriptor {
 public:
  using ChainingTransportDescriptor::ChainingTransportDescriptor;
  frtps::TransportInterface* create_transport() const override;
};

class TrimTransport final : public frtps::ChainingTransport {
 public:
  explicit TrimTransport(const TrimTransportDescriptor& d) : ChainingTransport(d), descriptor_(d) {}
  frtps::TransportDescriptorInterface* get_configuration() override { return &descriptor_; }
  bool send(rtps::SenderResource* low, const rtps::octet* buffer, std::uint32_t size,
            frtps::LocatorsIterator* begin, frtps::LocatorsIterator* end,
            const std::chrono::steady_clock::time_point& timeout) override {
    thread_local std::vector<std::uint8_t> datagram;
    datagram_to_send(buffer, size, datagram);
    return low->send(datagram.data(), static_cast<std::uint32_t>(datagram.size()), begin, end,
                     timeout);
  }
  void receive(frtps::TransportReceiverInterface* next, const rtps::octet* buffer,
               std::uint32_t size, const rtps::Locator_t& local,
               const rtps::Locator_t& remote) override {
    next->OnDataReceived(buffer, size, local, remote);
  }

 private:
  TrimTransportDescriptor descriptor_;
};

frtps::TransportInterface* TrimTransportDescriptor::create_transport() const {
  return new TrimTransport(*this);
}

}  // namespace

std::size_t trimmed_size(const std::uint8_t* data, std::size_t size) {
  if (data == nullptr || size < kRtpsHeaderBytes + kSubmessageHeaderBytes || data[0] != 'R' ||
      data[1] != 'T' || data[2] != 'P' || data[3] != 'S') {
    return size;
  }
  std::size_t at = kRtpsHeaderBytes;
  std::size_t last = size;  // where the last submessage starts
  while (at + kSubmessageHeaderBytes <= size) {
    const bool little = (data[at + 1] & kLittleEndianFlag) != 0;
    const std::size_t length =
        little
            ? static_cast<std::size_t>(data[at + 2]) | static_cast<std::size_t>(data[at + 3]) << 8
            : static_cast<std::size_t>(data[at + 3]) | static_cast<std::size_t>(data[at + 2]) << 8;
    // A length of 0 means "to the end of the message" (only the last submessage may say so).
    const std::size_t next = length == 0 ? size : at + kSubmessageHeaderBytes + length;
    if (next > size) return size;  // malformed: send as it is
    last = at;
    at = next;
    if (at == size) break;
  }
  if (at != size || last <= kRtpsHeaderBytes || data[last] != kStatisticsSubmessage) return size;
  return last;
}

void datagram_to_send(const std::uint8_t* data, std::size_t size, std::vector<std::uint8_t>& out) {
  const std::size_t n = trimmed_size(data, size);
  out.assign(data, data + n);
  if (n == size) return;  // nothing trimmed: Fast DDS's own layout, statistics included
  while (out.size() >= kStatisticsBytes + kRtpsHeaderBytes &&
         out[out.size() - kStatisticsBytes] == kStatisticsSubmessage) {
    out.insert(out.end(), {kPadSubmessage, kLittleEndianFlag, 0, 0});
  }
}

bool install_statistics_trim(eprosima::fastdds::dds::DomainParticipantQos& qos) {
  const std::string* value = nullptr;
  for (const auto& p : qos.properties().properties()) {
    if (p.name() == kTrimStatisticsProperty) value = &p.value();
  }
  if (value == nullptr || *value != "true") return false;
  for (auto& t : qos.transport().user_transports) {
    t = std::make_shared<TrimTransportDescriptor>(t);
  }
  return true;
}

}  // namespace convoy::dds
