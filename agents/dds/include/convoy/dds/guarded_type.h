#pragma once
// A generated type support whose deserialize never throws. fastddsgen 2.3's catches only
// Fast CDR's NotEnoughMemoryException; a payload with an unknown encapsulation (or any other
// Fast CDR error) throws out of DataReader::take_next_sample and ends the process — one
// datagram from anyone on the domain stops a vehicle (found by tests/fuzz/fuzz_wire). Guarded,
// such a payload fails to deserialize, and Fast DDS drops the sample as it drops any other
// that does not.

#include <exception>

#include <fastdds/dds/topic/TopicDataType.hpp>

namespace convoy::dds {

template <class PubSub>
class GuardedPubSub final : public PubSub {
 public:
  bool deserialize(eprosima::fastrtps::rtps::SerializedPayload_t* payload, void* data) override {
    try {
      return PubSub::deserialize(payload, data);
    } catch (const std::exception&) {  // Fast CDR's exceptions, and bad_alloc
      return false;
    }
  }
};

}  // namespace convoy::dds
