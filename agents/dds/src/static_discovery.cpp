#include "convoy/dds/static_discovery.h"

#include <algorithm>
#include <sstream>

#include <fastrtps/attributes/PublisherAttributes.h>
#include <fastrtps/attributes/SubscriberAttributes.h>
#include <fastrtps/xmlparser/XMLProfileManager.h>

#include "convoy/dds/participant.h"
#include "convoy/dds/topics.h"
#include "convoy_typesPubSubTypes.h"

namespace convoy::dds {

namespace {

// Participant and topic names come from mission files: escaped for XML.
std::string escaped(const std::string& s) {
  std::string out;
  for (const char c : s) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&apos;"; break;
      default: out += c;
    }
  }
  return out;
}

template <class PubSub>
void add_role(std::vector<StaticEndpoint>& out, const QosLibrary& qos, const std::string& role,
              const std::string& topic) {
  using eprosima::fastrtps::xmlparser::XMLP_ret;
  using eprosima::fastrtps::xmlparser::XMLProfileManager;
  PubSub type;
  StaticEndpoint w;
  w.topic = topic;
  w.type = type.getName();
  w.keyed = type.m_isGetKeyDefined;
  StaticEndpoint r = w;
  w.writer = true;
  r.writer = false;
  w.user_id = endpoint_user_id(role, true, 0);
  r.user_id = endpoint_user_id(role, false, 0);
  eprosima::fastrtps::PublisherAttributes pa;
  eprosima::fastrtps::SubscriberAttributes sa;
  if (XMLProfileManager::fillPublisherAttributes(qos.writer_profile(role), pa, false) !=
          XMLP_ret::XML_OK ||
      XMLProfileManager::fillSubscriberAttributes(qos.reader_profile(role), sa, false) !=
          XMLP_ret::XML_OK) {
    throw DdsError("dds: the profiles of role '" + role + "' are not in " + qos.file());
  }
  w.reliable = pa.qos.m_reliability.kind == eprosima::fastdds::dds::RELIABLE_RELIABILITY_QOS;
  w.transient_local =
      pa.qos.m_durability.kind == eprosima::fastdds::dds::TRANSIENT_LOCAL_DURABILITY_QOS;
  r.reliable = sa.qos.m_reliability.kind == eprosima::fastdds::dds::RELIABLE_RELIABILITY_QOS;
  r.transient_local =
      sa.qos.m_durability.kind == eprosima::fastdds::dds::TRANSIENT_LOCAL_DURABILITY_QOS;
  out.push_back(w);
  out.push_back(r);
}

}  // namespace

std::vector<StaticEndpoint> fleet_endpoints(const QosLibrary& qos) {
  std::vector<StaticEndpoint> out;
  add_role<convoy_idl::TrajectoryPointPubSubType>(out, qos, kRoleTrajectoryPoint,
                                                  kTrajectoryPointTopic);
  add_role<convoy_idl::NeighbourErrorPubSubType>(out, qos, kRoleNeighbourError,
                                                 kNeighbourErrorTopic);
  add_role<convoy_idl::NodeReportPubSubType>(out, qos, kRoleNodeReport, kNodeReportTopic);
  add_role<convoy_idl::TaskPubSubType>(out, qos, kRoleTask, kTaskTopic);
  add_role<convoy_idl::BidPubSubType>(out, qos, kRoleBid, kBidTopic);
  add_role<convoy_idl::ConvoyStatusPubSubType>(out, qos, kRoleConvoyStatus, kConvoyStatusTopic);
  add_role<convoy_idl::GroundCommandPubSubType>(out, qos, kRoleGroundCommand, kGroundCommandTopic);
  add_role<convoy_idl::SimClockPubSubType>(out, qos, kRoleSimClock, kSimClockTopic);
  return out;
}

int endpoint_user_id(const std::string& role, bool writer, int participant) {
  const std::vector<std::string> roles = all_roles();
  const auto it = std::find(roles.begin(), roles.end(), role);
  if (it == roles.end()) throw DdsError("dds: no endpoint id for unknown role '" + role + "'");
  return kIdsPerParticipant * participant + 2 * static_cast<int>(it - roles.begin()) +
         (writer ? 1 : 2);
}

std::string vehicle_participant_name(const std::string& vehicle) {
  return "agent_" + vehicle;
}

std::vector<std::string> fleet_participant_names(const std::vector<std::string>& vehicles) {
  std::vector<std::string> names;
  for (const std::string& v : vehicles) names.push_back(vehicle_participant_name(v));
  for (const char* other : {"convoy_gs", "sim_server_clock", "inject_faults"}) {
    names.emplace_back(other);
  }
  return names;
}

std::string static_edp_xml(const std::vector<std::string>& names,
                           const std::vector<StaticEndpoint>& endpoints) {
  std::ostringstream x;
  x << "<?xml version=\"1.0\" encoding=\"UTF-8\"?><staticdiscovery>";
  for (std::size_t i = 0; i < names.size(); ++i) {
    x << "<participant><name>" << escaped(names[i]) << "</name>";
    for (const StaticEndpoint& e : endpoints) {
      const char* tag = e.writer ? "writer" : "reader";
      x << '<' << tag << "><userId>" << e.user_id + kIdsPerParticipant * static_cast<int>(i)
        << "</userId><topicName>" << escaped(e.topic) << "</topicName><topicDataType>"
        << escaped(e.type) << "</topicDataType><topicKind>" << (e.keyed ? "WITH_KEY" : "NO_KEY")
        << "</topicKind><reliabilityQos>"
        << (e.reliable ? "RELIABLE_RELIABILITY_QOS" : "BEST_EFFORT_RELIABILITY_QOS")
        << "</reliabilityQos><durabilityQos>"
        << (e.transient_local ? "TRANSIENT_LOCAL_DURABILITY_QOS" : "VOLATILE_DURABILITY_QOS")
        << "</durabilityQos></" << tag << '>';
    }
    x << "</participant>";
  }
  x << "</staticdiscovery>";
  return x.str();
}

}  // namespace convoy::dds
