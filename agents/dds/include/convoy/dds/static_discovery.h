#pragma once
// Static endpoint discovery for narrow radios. Fast DDS's simple discovery sends every
// endpoint's description (about 350 B each, 13 per vehicle) reliably to every participant it
// meets: 30 kB per vehicle in the first second, which a 64 kbit/s radio with a 500 ms queue
// drops, and whose repairs then fill the link for good (measured: discovery never completed).
// With static discovery nothing but the participant announcements crosses the link: every
// process knows the fleet's endpoints in advance from the roles (topics.h) and the profile
// set, and each announcement lists the ids of the endpoints its participant has.
//
// A participant profile turns it on with <EDP>STATIC</EDP>; the Participant then describes
// the fleet (static_edp_xml) and numbers each endpoint by role (endpoint_user_id). The remote
// QoS that matching sees is only reliability and durability: profiles used with static
// discovery must not ask for more (no deadline, liveliness lease or disabled positive acks).

#include <string>
#include <vector>

namespace convoy::dds {

class QosLibrary;

/// One endpoint a fleet participant may have.
struct StaticEndpoint {
  int user_id = 0;  ///< of participant 0; static_edp_xml numbers each participant's on
  bool writer = true;
  std::string topic;
  std::string type;
  bool keyed = false;
  bool reliable = false;
  bool transient_local = false;
};

/// Ids a participant's endpoints take: Fast DDS wants them unique over the whole document.
inline constexpr int kIdsPerParticipant = 32;

/// The id of the writer (or reader) of `role` on the `participant`-th participant of
/// fleet_participant_names(): kIdsPerParticipant * participant + 2 i + 1 for the writer of the
/// i-th role of all_roles(), + 2 i + 2 for its reader. Throws DdsError for an unknown role.
int endpoint_user_id(const std::string& role, bool writer, int participant);

/// The names of the fleet participants of a fleet of `vehicles`: each vehicle's agent, the
/// ground station, the sim server's clock and the fault injector.
std::vector<std::string> fleet_participant_names(const std::vector<std::string>& vehicles);

/// The participant name of a vehicle's agent on the fleet network.
std::string vehicle_participant_name(const std::string& vehicle);

/// Every endpoint of the fleet network (its roles' topics and types), with the reliability and
/// durability of the library's profiles for it.
std::vector<StaticEndpoint> fleet_endpoints(const QosLibrary& qos);

/// Fast DDS's static discovery document ("data://" + this) in which the i-th participant of
/// `names` may have every endpoint of `endpoints`, its ids moved on by i kIdsPerParticipant
/// (pure).
std::string static_edp_xml(const std::vector<std::string>& names,
                           const std::vector<StaticEndpoint>& endpoints);

}  // namespace convoy::dds
