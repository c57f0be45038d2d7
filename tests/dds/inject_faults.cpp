// inject_faults: a hostile participant for the DDS tests. Publishes malformed samples on the
// fleet topics (NaN, infinite and out-of-range values, a bad vehicle name) and on one
// vehicle's bus (NaN navigation, an impossible thruster command), so a test can check that
// every receiver drops and counts them and acts on none.
//
// With --forge-as NAME it sends well-formed fleet samples instead, each claiming to come from
// vehicle NAME (a point, a node report, a neighbour error, a bid, a waypoint task), and
// touches no bus: run under --secure with another vehicle's certificate, every receiver must
// drop them as forged (writer_identity.h).

#include <CLI/CLI.hpp>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <thread>

#include "convoy/dds/network_emulation.h"
#include "convoy/dds/participant.h"
#include "convoy/dds/topics.h"
#include "convoy_typesPubSubTypes.h"

int main(int argc, char** argv) {
  CLI::App app{"Publishes malformed convoy samples (for tests)"};
  std::string vehicle = "abe";
  std::string recipient = "deb";
  int rounds = 3;
  std::string forge_as;
  int wait_readers = 0;
  convoy::dds::DdsOptions dds;
  app.add_option("--vehicle", vehicle, "vehicle whose bus gets bad navigation and commands");
  app.add_option("--recipient", recipient, "vehicle the bad trajectory points are sent to");
  app.add_option("--rounds", rounds, "times each bad sample is sent, 0.3 s apart");
  app.add_option("--forge-as", forge_as, "send well-formed fleet samples in this vehicle's name");
  app.add_option("--wait-readers", wait_readers,
                 "first wait (at most 20 s) until this many point readers have matched");
  convoy::dds::add_dds_options(app, dds);
  CLI11_PARSE(app, argc, argv);
  namespace d = convoy::dds;
  try {
    dds.default_identity("inject_faults");
    const auto qos = d::QosLibrary::load(dds, d::all_roles());
    const auto network = d::NetworkEmulation::from_options(dds, "inject_faults");
    d::Participant fleet(qos, dds.fleet_domain(), "inject_faults", nullptr, network.get());
    auto* pw =
        fleet.writer(fleet.topic<convoy_idl::TrajectoryPointPubSubType>(d::kTrajectoryPointTopic),
                     d::kRoleTrajectoryPoint);
    auto* nw = fleet.writer(fleet.topic<convoy_idl::NodeReportPubSubType>(d::kNodeReportTopic),
                            d::kRoleNodeReport);
    auto* bw = fleet.writer(fleet.topic<convoy_idl::BidPubSubType>(d::kBidTopic), d::kRoleBid);
    auto* ew =
        fleet.writer(fleet.topic<convoy_idl::NeighbourErrorPubSubType>(d::kNeighbourErrorTopic),
                     d::kRoleNeighbourError);
    if (!forge_as.empty()) {
      auto* tw = fleet.writer(fleet.topic<convoy_idl::TaskPubSubType>(d::kTaskTopic), d::kRoleTask);
      std::this_thread::sleep_for(std::chrono::milliseconds(1500));  // discovery
      eprosima::fastdds::dds::PublicationMatchedStatus matched;
      for (int i = 0; i < 200; ++i) {  // a secured handshake per reader: at most 20 s
        pw->get_publication_matched_status(matched);
        if (matched.current_count >= wait_readers) break;
        std::this_thread::sleep_for(std::chrono::milliseconds(100));
      }
      int sent = 0;
      for (int round = 0; round < rounds; ++round) {
        convoy_idl::TrajectoryPoint p;
        p.sender(forge_as);
        p.recipient(recipient);
        p.seq(2000000 + static_cast<unsigned>(round));
        p.x_m(0.0);
        p.y_m(0.0);
        p.speed_mps(1.0);
        pw->write(&p);
        convoy_idl::NodeReport n;  // in the start area, where it would stall the others
        n.vehicle(forge_as);
        n.x_m(35.0);
        n.y_m(-10.0);
        n.role(convoy_idl::ROLE_FOLLOWER);
        nw->write(&n);
        convoy_idl::NeighbourError e;
        e.vehicle(forge_as);
        e.rank(1);
        e.range_error_m(4.0);
        ew->write(&e);
        convoy_idl::Bid b;
        b.task_id(1);
        b.bidder(forge_as);
        b.cost_m(0.5);
        bw->write(&b);
        convoy_idl::Task t;  // a route to nowhere, as if from the ground station
        t.task_id(900000 + static_cast<unsigned>(round));
        t.kind(convoy_idl::TASK_WAYPOINT);
        t.issuer(forge_as);
        t.laps(1);
        t.speed_mps(1.0);
        t.points().push_back(convoy_idl::Point2D());
        tw->write(&t);
        sent += 5;
        std::this_thread::sleep_for(std::chrono::milliseconds(300));
      }
      std::printf("inject_faults: sent %d samples forged as %s\n", sent, forge_as.c_str());
      return 0;
    }
    d::Participant bus(qos, dds.bus_domain(), "inject_faults_bus");
    auto* navw =
        bus.writer(bus.topic<convoy_idl::NavigationStatePubSubType>(d::navigation_topic(vehicle)),
                   d::kRoleNavigation);
    auto* cmdw = bus.writer(
        bus.topic<convoy_idl::ThrusterCommandPubSubType>(d::thruster_command_topic(vehicle)),
        d::kRoleThrusterCommand);
    std::this_thread::sleep_for(std::chrono::milliseconds(1500));  // discovery
    const double nan = std::numeric_limits<double>::quiet_NaN();
    const double inf = std::numeric_limits<double>::infinity();
    int sent = 0;
    for (int round = 0; round < rounds; ++round) {
      convoy_idl::TrajectoryPoint p;  // NaN position, addressed to a real follower
      p.sender("intruder");
      p.recipient(recipient);
      p.seq(1000000 + static_cast<unsigned>(round));
      p.x_m(nan);
      p.y_m(1.0);
      pw->write(&p);
      convoy_idl::NodeReport n;  // infinite position
      n.vehicle("ghost" + std::to_string(round));
      n.x_m(inf);
      n.role(convoy_idl::ROLE_FOLLOWER);
      nw->write(&n);
      convoy_idl::Bid b;  // negative cost
      b.task_id(1);
      b.bidder("liar");
      b.cost_m(-5.0);
      bw->write(&b);
      convoy_idl::NeighbourError e;  // a name no vehicle may have
      e.vehicle("bad name;rm");
      e.rank(1);
      ew->write(&e);
      convoy_idl::NavigationState nav;  // NaN heading on the vehicle's own bus
      nav.vehicle(vehicle);
      nav.heading_deg(nan);
      nav.stamp_s(1e9);
      navw->write(&nav);
      convoy_idl::ThrusterCommand c;  // far beyond 100 %
      c.vehicle(vehicle);
      c.left_pct(1e6);
      c.right_pct(nan);
      c.stamp_s(1e9);
      cmdw->write(&c);
      sent += 6;
      std::this_thread::sleep_for(std::chrono::milliseconds(300));
    }
    std::printf("inject_faults: sent %d malformed samples\n", sent);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "inject_faults: %s\n", e.what());
    return 1;
  }
  return 0;
}
