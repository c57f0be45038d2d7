// Loads qos/convoy_qos.xml and checks every profile's QoS values against what each topic role
// needs (see the comments in the file), that each writer/reader pair is compatible, that the
// lossy_radio set overrides what it should, and that bad files and names fail clearly.

#include <gtest/gtest.h>
#include <unistd.h>

#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fstream>

#include "convoy/common/validation.h"
#include "convoy/dds/participant.h"
#include "convoy/dds/topics.h"

namespace convoy::dds {
namespace {

using namespace eprosima::fastdds::dds;
using eprosima::fastrtps::types::ReturnCode_t;

constexpr int kDomain = 159;

double seconds(const eprosima::fastrtps::Duration_t& d) {
  return static_cast<double>(d.seconds) + 1e-9 * static_cast<double>(d.nanosec);
}

class QosProfiles : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    qos_ = new QosLibrary(QosLibrary::load(DdsOptions{}, all_roles()));
    participant_ = new Participant(*qos_, kDomain, "qos_test");
    publisher_ = participant_->get()->create_publisher(PUBLISHER_QOS_DEFAULT);
    subscriber_ = participant_->get()->create_subscriber(SUBSCRIBER_QOS_DEFAULT);
  }
  static void TearDownTestSuite() {
    participant_->get()->delete_publisher(publisher_);
    participant_->get()->delete_subscriber(subscriber_);
    delete participant_;
    delete qos_;
  }
  static DataWriterQos writer(const std::string& profile) {
    DataWriterQos q;
    EXPECT_EQ(publisher_->get_datawriter_qos_from_profile(profile, q), ReturnCode_t::RETCODE_OK)
        << profile;
    return q;
  }
  static DataReaderQos reader(const std::string& profile) {
    DataReaderQos q;
    EXPECT_EQ(subscriber_->get_datareader_qos_from_profile(profile, q), ReturnCode_t::RETCODE_OK)
        << profile;
    return q;
  }
  static QosLibrary* qos_;
  static Participant* participant_;
  static Publisher* publisher_;
  static Subscriber* subscriber_;
};
QosLibrary* QosProfiles::qos_ = nullptr;
Participant* QosProfiles::participant_ = nullptr;
Publisher* QosProfiles::publisher_ = nullptr;
Subscriber* QosProfiles::subscriber_ = nullptr;

TEST_F(QosProfiles, TrajectoryPointsAreNeverLost) {
  const DataWriterQos w = writer("trajectory_point_writer");
  EXPECT_EQ(w.reliability().kind, RELIABLE_RELIABILITY_QOS);
  EXPECT_EQ(w.history().kind, KEEP_ALL_HISTORY_QOS);
  EXPECT_EQ(w.durability().kind, TRANSIENT_LOCAL_DURABILITY_QOS);
  EXPECT_DOUBLE_EQ(seconds(w.reliable_writer_qos().times.heartbeatPeriod), 0.2);
  EXPECT_GE(w.resource_limits().max_samples_per_instance, 5000);
  EXPECT_LE(seconds(w.reliability().max_blocking_time), 0.05);  // a full history cannot stall
  const DataReaderQos r = reader("trajectory_point_reader");
  EXPECT_EQ(r.reliability().kind, RELIABLE_RELIABILITY_QOS);
  EXPECT_EQ(r.history().kind, KEEP_ALL_HISTORY_QOS);
  EXPECT_EQ(r.durability().kind, TRANSIENT_LOCAL_DURABILITY_QOS);
  EXPECT_GE(r.resource_limits().max_instances, 50);
}

TEST_F(QosProfiles, NeighbourErrorsKeepOnlyTheNewest) {
  const DataWriterQos w = writer("neighbour_error_writer");
  EXPECT_EQ(w.reliability().kind, BEST_EFFORT_RELIABILITY_QOS);
  EXPECT_EQ(w.history().kind, KEEP_LAST_HISTORY_QOS);
  EXPECT_EQ(w.history().depth, 1);
  EXPECT_EQ(reader("neighbour_error_reader").reliability().kind, BEST_EFFORT_RELIABILITY_QOS);
}

TEST_F(QosProfiles, NodeReportsAreBestEffortOnePerVehicle) {
  const DataWriterQos w = writer("node_report_writer");
  const DataReaderQos r = reader("node_report_reader");
  EXPECT_EQ(w.reliability().kind, BEST_EFFORT_RELIABILITY_QOS);
  EXPECT_EQ(w.history().depth, 1);
  EXPECT_GE(r.resource_limits().max_instances, 200);
}

// A deadline, a lifespan or a topic liveliness lease restarts a timer on every sample, and
// each restart wakes the participant's event thread (a fifth of the fleet's CPU at warp 10):
// no profile of any set has one. What they would watch is watched in sim time by the code.
TEST_F(QosProfiles, NoProfileRestartsATimerPerSample) {
  using eprosima::fastrtps::c_TimeInfinite;
  for (const char* set : {"", "lossy_radio", "narrow_radio"}) {
    DdsOptions o;
    o.qos_set = set;
    const QosLibrary lib = QosLibrary::load(o, all_roles());
    for (const std::string& role : all_roles()) {
      const DataWriterQos w = writer(lib.writer_profile(role));
      const DataReaderQos r = reader(lib.reader_profile(role));
      EXPECT_EQ(w.deadline().period, c_TimeInfinite) << set << " " << role;
      EXPECT_EQ(r.deadline().period, c_TimeInfinite) << set << " " << role;
      EXPECT_EQ(w.lifespan().duration, c_TimeInfinite) << set << " " << role;
      EXPECT_EQ(r.lifespan().duration, c_TimeInfinite) << set << " " << role;
      EXPECT_EQ(w.liveliness().lease_duration, c_TimeInfinite) << set << " " << role;
      EXPECT_EQ(r.liveliness().lease_duration, c_TimeInfinite) << set << " " << role;
    }
  }
}

TEST_F(QosProfiles, TasksReachLateVehiclesAndBidsAreReliable) {
  EXPECT_EQ(writer("task_writer").reliability().kind, RELIABLE_RELIABILITY_QOS);
  EXPECT_EQ(writer("task_writer").durability().kind, TRANSIENT_LOCAL_DURABILITY_QOS);
  EXPECT_EQ(reader("task_reader").durability().kind, TRANSIENT_LOCAL_DURABILITY_QOS);
  EXPECT_EQ(writer("bid_writer").reliability().kind, RELIABLE_RELIABILITY_QOS);
  EXPECT_EQ(reader("bid_reader").reliability().kind, RELIABLE_RELIABILITY_QOS);
  // Every (task, bidder) pair is an instance: the default 10 lost the third auction's bids.
  EXPECT_GE(reader("bid_reader").resource_limits().max_instances, 5000);
  EXPECT_GE(reader("task_reader").resource_limits().max_instances, 1000);
  EXPECT_EQ(writer("ground_command_writer").reliability().kind, RELIABLE_RELIABILITY_QOS);
  EXPECT_EQ(reader("ground_command_reader").durability().kind, VOLATILE_DURABILITY_QOS);
}

TEST_F(QosProfiles, ControlLoopTopicsKeepOnlyTheNewest) {
  for (const char* role : {kRoleNavigation, kRoleThrusterCommand}) {
    const DataWriterQos w = writer(std::string(role) + "_writer");
    const DataReaderQos r = reader(std::string(role) + "_reader");
    EXPECT_EQ(w.reliability().kind, BEST_EFFORT_RELIABILITY_QOS) << role;
    EXPECT_EQ(w.history().kind, KEEP_LAST_HISTORY_QOS) << role;
    EXPECT_EQ(w.history().depth, 1) << role;
    EXPECT_EQ(r.history().depth, 1) << role;
  }
  EXPECT_EQ(writer("sim_clock_writer").reliability().kind, BEST_EFFORT_RELIABILITY_QOS);
}

TEST_F(QosProfiles, EveryPairIsCompatible) {
  for (const std::string& role : all_roles()) {
    const DataWriterQos w = writer(role + "_writer");
    const DataReaderQos r = reader(role + "_reader");
    // A killed reader must never be able to stall a writer through a shared-memory lock.
    EXPECT_EQ(w.data_sharing().kind(), OFF) << role;
    EXPECT_EQ(r.data_sharing().kind(), OFF) << role;
    EXPECT_FALSE(w.reliability().kind == BEST_EFFORT_RELIABILITY_QOS &&
                 r.reliability().kind == RELIABLE_RELIABILITY_QOS)
        << role;
    EXPECT_FALSE(w.durability().kind == VOLATILE_DURABILITY_QOS &&
                 r.durability().kind == TRANSIENT_LOCAL_DURABILITY_QOS)
        << role;
  }
}

TEST_F(QosProfiles, LossyRadioSetOverridesSomeRolesAndKeepsTheRest) {
  DdsOptions o;
  o.qos_set = "lossy_radio";
  const QosLibrary lossy = QosLibrary::load(o, all_roles());
  EXPECT_EQ(lossy.writer_profile(kRoleTrajectoryPoint), "lossy_radio.trajectory_point_writer");
  EXPECT_EQ(lossy.reader_profile(kRoleTrajectoryPoint), "trajectory_point_reader");
  EXPECT_EQ(lossy.writer_profile(kRoleGroundCommand), "ground_command_writer");
  EXPECT_EQ(lossy.writer_profile(kRoleTask), "lossy_radio.task_writer");
  // Bids must all be heard inside the 2 sim s bid window: fast repairs.
  EXPECT_DOUBLE_EQ(
      seconds(writer(lossy.writer_profile(kRoleBid)).reliable_writer_qos().times.heartbeatPeriod),
      0.02);
  const DataWriterQos w = writer(lossy.writer_profile(kRoleTrajectoryPoint));
  EXPECT_DOUBLE_EQ(seconds(w.reliable_writer_qos().times.heartbeatPeriod), 0.02);
  EXPECT_EQ(w.history().kind, KEEP_ALL_HISTORY_QOS);
  // Node reports and neighbour errors are the plain ones: the agents' timeouts (sim s) ride
  // out a burst of loss, not a longer lease or lifespan.
  EXPECT_EQ(lossy.writer_profile(kRoleNodeReport), "node_report_writer");
  EXPECT_EQ(lossy.writer_profile(kRoleNeighbourError), "neighbour_error_writer");
  for (const std::string& role : all_roles()) {
    EXPECT_EQ(writer(lossy.writer_profile(role)).data_sharing().kind(), OFF) << role;
    EXPECT_EQ(reader(lossy.reader_profile(role)).data_sharing().kind(), OFF) << role;
  }
}

TEST_F(QosProfiles, NarrowRadioSetCutsTheControlTrafficOfTheFleetOnly) {
  DdsOptions o;
  o.qos_set = "narrow_radio";
  const QosLibrary narrow = QosLibrary::load(o, all_roles());
  // The fleet participant changes, the vehicle bus keeps its profile.
  EXPECT_EQ(narrow.fleet_participant_profile(), "narrow_radio.convoy_participant");
  EXPECT_EQ(narrow.participant_profile(), "convoy_participant");
  o.participant_profile = "convoy_participant_udp";
  EXPECT_EQ(QosLibrary::load(o, all_roles()).fleet_participant_profile(),
            "narrow_radio.convoy_participant_udp");
  o.participant_profile = "convoy_participant_discovery_client";  // the set has none: kept
  EXPECT_EQ(QosLibrary::load(o, all_roles()).fleet_participant_profile(),
            "convoy_participant_discovery_client");
  EXPECT_EQ(qos_->fleet_participant_profile(), "convoy_participant");

  DomainParticipantQos p;
  ASSERT_EQ(DomainParticipantFactory::get_instance()->get_participant_qos_from_profile(
                narrow.fleet_participant_profile(), p),
            ReturnCode_t::RETCODE_OK);
  ASSERT_EQ(p.transport().user_transports.size(), 1u);
  EXPECT_EQ(p.transport().user_transports[0]->max_message_size(), 1400u);
  EXPECT_DOUBLE_EQ(seconds(p.wire_protocol().builtin.discovery_config.leaseDuration), 6.0);
  EXPECT_TRUE(p.wire_protocol().builtin.discovery_config.use_STATIC_EndpointDiscoveryProtocol);
  EXPECT_FALSE(p.wire_protocol().builtin.use_WriterLivelinessProtocol);

  const std::vector<std::string> fleet = {
      kRoleTrajectoryPoint, kRoleNeighbourError, kRoleNodeReport, kRoleTask, kRoleBid,
      kRoleConvoyStatus,    kRoleGroundCommand};
  for (const std::string& role : fleet) {
    const DataWriterQos w = writer(narrow.writer_profile(role));
    const DataReaderQos r = reader(narrow.reader_profile(role));
    EXPECT_EQ(narrow.writer_profile(role), "narrow_radio." + role + "_writer");
    EXPECT_EQ(w.publish_mode().kind, ASYNCHRONOUS_PUBLISH_MODE) << role;
    // No topic liveliness: its assertions were a third of the datagrams.
    EXPECT_EQ(w.liveliness().lease_duration, eprosima::fastrtps::c_TimeInfinite) << role;
    EXPECT_EQ(r.liveliness().lease_duration, eprosima::fastrtps::c_TimeInfinite) << role;
    if (w.reliability().kind == RELIABLE_RELIABILITY_QOS) {
      // Heartbeats at most 4 a second. Positive acknowledgements stay on: a reader that has
      // them on matches no writer that has them off, and static discovery shows it the default.
      EXPECT_FALSE(w.reliable_writer_qos().disable_positive_acks.enabled) << role;
      EXPECT_FALSE(r.reliable_reader_qos().disable_positive_ACKs.enabled) << role;
      EXPECT_GE(seconds(w.reliable_writer_qos().times.heartbeatPeriod), 0.25) << role;
      EXPECT_EQ(r.reliability().kind, RELIABLE_RELIABILITY_QOS) << role;
    }
    EXPECT_EQ(w.durability().kind, writer(role + "_writer").durability().kind) << role;
    // Static discovery shows a reader the remote writer's default deadline (infinite).
    EXPECT_EQ(r.deadline().period, eprosima::fastrtps::c_TimeInfinite) << role;
    EXPECT_EQ(w.data_sharing().kind(), OFF) << role;
  }
  // Points still must not be lost.
  EXPECT_EQ(writer(narrow.writer_profile(kRoleTrajectoryPoint)).history().kind,
            KEEP_ALL_HISTORY_QOS);
  // The vehicle bus is never the radio's.
  EXPECT_EQ(narrow.writer_profile(kRoleNavigation), "navigation_writer");
  EXPECT_EQ(narrow.writer_profile(kRoleSimClock), "sim_clock_writer");
}

TEST_F(QosProfiles, ParticipantProfiles) {
  auto* f = DomainParticipantFactory::get_instance();
  DomainParticipantQos p;
  ASSERT_EQ(f->get_participant_qos_from_profile("convoy_participant", p), ReturnCode_t::RETCODE_OK);
  EXPECT_DOUBLE_EQ(seconds(p.wire_protocol().builtin.discovery_config.leaseDuration), 4.0);
  EXPECT_FALSE(p.transport().use_builtin_transports);
  EXPECT_EQ(p.transport().user_transports.size(), 1u);  // loopback UDP
  ASSERT_EQ(f->get_participant_qos_from_profile("convoy_participant_shm", p),
            ReturnCode_t::RETCODE_OK);
  EXPECT_EQ(p.transport().user_transports.size(), 2u);  // shared memory + loopback UDP
  ASSERT_EQ(f->get_participant_qos_from_profile("convoy_participant_udp", p),
            ReturnCode_t::RETCODE_OK);
  EXPECT_EQ(p.transport().user_transports.size(), 1u);
  ASSERT_EQ(f->get_participant_qos_from_profile("convoy_participant_discovery_client", p),
            ReturnCode_t::RETCODE_OK);
  EXPECT_EQ(p.wire_protocol().builtin.discovery_config.discoveryProtocol,
            eprosima::fastrtps::rtps::DiscoveryProtocol_t::CLIENT);
  EXPECT_EQ(p.wire_protocol().builtin.discovery_config.m_DiscoveryServers.size(), 1u);
}

std::string write_temp(const std::string& name, const std::string& text) {
  const std::string path = ::testing::TempDir() + name;
  std::ofstream(path) << text;
  return path;
}

TEST(QosFile, MissingFileNamesThePath) {
  DdsOptions o;
  o.qos_file = "/nonexistent/convoy_qos.xml";
  try {
    QosLibrary::load(o, all_roles());
    FAIL() << "expected a ConfigError";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/convoy_qos.xml"), std::string::npos);
  }
}

TEST(QosFile, InvalidXmlIsRejectedWithThePath) {
  DdsOptions o;
  o.qos_file = write_temp("bad_qos.xml",
                          "<dds xmlns=\"http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles\">"
                          "<profiles><data_writer profile_name=\"x_writer\"><qos><reliability>"
                          "<kind>SOMETIMES</kind></reliability></qos></data_writer></profiles>"
                          "</dds>");
  try {
    QosLibrary::load(o, {});
    FAIL() << "expected a ConfigError";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("bad_qos.xml"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("not valid"), std::string::npos) << e.what();
  }
}

TEST(QosFile, MissingProfileAndUnknownSetAreNamed) {
  DdsOptions o;
  try {
    QosLibrary::load(o, {"no_such_role"});
    FAIL() << "expected a ConfigError";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("no_such_role_writer"), std::string::npos) << e.what();
  }
  o.qos_set = "no_such_set";
  EXPECT_THROW(QosLibrary::load(o, all_roles()), ConfigError);
  o.qos_set.clear();
  o.participant_profile = "no_such_participant";
  EXPECT_THROW(QosLibrary::load(o, all_roles()), ConfigError);
}

TEST(QosFile, EnvironmentVariableNamesTheFile) {
  ::setenv("FASTDDS_DEFAULT_PROFILES_FILE", "/nonexistent/from_env.xml", 1);
  try {
    QosLibrary::load(DdsOptions{}, all_roles());
    FAIL() << "expected a ConfigError";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("FASTDDS_DEFAULT_PROFILES_FILE"), std::string::npos);
  }
  ::unsetenv("FASTDDS_DEFAULT_PROFILES_FILE");
}

}  // namespace
}  // namespace convoy::dds
