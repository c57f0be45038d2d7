// Fuzz target: every IDL type from the wire. The first byte picks the type, the rest is its
// serialized payload as a reader would get it; what deserializes goes through the wire-to-core
// conversion and the receivers' sanitiser, as DdsFleetPort and the vehicle bus do.

#include <cstddef>
#include <cstdint>
#include <cstring>

#include "convoy/dds/guarded_type.h"
#include "convoy/dds/wire.h"
#include "convoy/fleet/sanitize.h"
#include "convoy_typesPubSubTypes.h"

namespace {

// As the readers decode (Participant::topic registers the guarded type).
template <class PubSub>
bool decode(const std::uint8_t* data, std::size_t size, typename PubSub::type& out) {
  convoy::dds::GuardedPubSub<PubSub> type;
  eprosima::fastrtps::rtps::SerializedPayload_t payload(static_cast<std::uint32_t>(size));
  if (size > 0) std::memcpy(payload.data, data, size);
  payload.length = static_cast<std::uint32_t>(size);
  return type.deserialize(&payload, &out);
}

template <class PubSub>
void fleet_kind(const std::uint8_t* data, std::size_t size) {
  typename PubSub::type wire;
  if (!decode<PubSub>(data, size, wire)) return;
  convoy::fleet::RejectCounters rejected;
  auto m = convoy::dds::from_wire(wire);
  if constexpr (requires { m.has_value(); }) {
    if (m) (void)convoy::fleet::sanitize(convoy::fleet::FleetMessage(*m), rejected);
  } else {
    (void)convoy::fleet::sanitize(convoy::fleet::FleetMessage(m), rejected);
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 1) return 0;
  const std::uint8_t kind = data[0] % 10;
  ++data;
  --size;
  switch (kind) {
    case 0: fleet_kind<convoy_idl::TrajectoryPointPubSubType>(data, size); break;
    case 1: fleet_kind<convoy_idl::NeighbourErrorPubSubType>(data, size); break;
    case 2: fleet_kind<convoy_idl::NodeReportPubSubType>(data, size); break;
    case 3: fleet_kind<convoy_idl::TaskPubSubType>(data, size); break;
    case 4: fleet_kind<convoy_idl::BidPubSubType>(data, size); break;
    case 5: fleet_kind<convoy_idl::ConvoyStatusPubSubType>(data, size); break;
    case 6: fleet_kind<convoy_idl::GroundCommandPubSubType>(data, size); break;
    case 7: {
      convoy_idl::NavigationState nav;
      if (decode<convoy_idl::NavigationStatePubSubType>(data, size, nav)) {
        (void)convoy::dds::nav_from_wire(nav);
      }
      break;
    }
    case 8: {
      convoy_idl::ThrusterCommand cmd;
      (void)decode<convoy_idl::ThrusterCommandPubSubType>(data, size, cmd);
      break;
    }
    default: {
      convoy_idl::SimClock clock;
      (void)decode<convoy_idl::SimClockPubSubType>(data, size, clock);
      break;
    }
  }
  return 0;
}
