#pragma once
// One vehicle's autonomy: helm + behaviours + auctions + frontseat, connected to the world only
// through ports — own navigation in, thruster command out, fleet messages in and out through a
// FleetPort (the in-memory bus or DDS). Call tick() once per control period with sim time.
//
// Roles follow the auctions: idle (no objective: all-stop) until it wins a task; the leader
// runs the waypoint behaviour and seeds trajectory points (ConvoyPD leader mode); followers run
// ConvoyPD (policies pd, pd_psc) or ConvoyBaseline (policy baseline). Collision avoidance and
// the operating region run in every assigned role. Every received sample is sanitised; bad
// ones are dropped and counted.

#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "convoy/auction/auction_engine.h"
#include "convoy/behaviours/collision_avoidance.h"
#include "convoy/behaviours/convoy_baseline.h"
#include "convoy/behaviours/convoy_pd.h"
#include "convoy/behaviours/op_region.h"
#include "convoy/behaviours/waypoint.h"
#include "convoy/fleet/fleet_port.h"
#include "convoy/frontseat/frontseat.h"
#include "convoy/helm/helm.h"

namespace convoy::agent {

struct AgentParams {
  std::string name;
  behaviours::Policy policy = behaviours::Policy::kPdPsc;
  behaviours::WaypointParams waypoint;  ///< capture/slip/lead; the route comes with the task
  behaviours::ConvoyPdParams convoy_pd;
  behaviours::BaselineParams baseline;
  behaviours::CollisionAvoidanceParams collision_avoidance;
  behaviours::OpRegionParams op_region;
  auction::AuctionParams auction;
  frontseat::FrontseatParams frontseat;
  double node_report_period_s = 0.5;
  double status_period_s = 1.0;
  double contact_timeout_s = 10.0;  ///< contacts silent this long are forgotten
  /// A convoy member silent this long (sim s) is declared lost, as when the network reports
  /// its participant gone: it leaves the chain and its follower closes up on the one ahead.
  /// It stays an obstacle where it was last seen.
  double peer_lost_timeout_s = 8.0;
  void validate() const;  ///< throws convoy::ConfigError
};

/// Own navigation from the vehicle bus (the helm's view of it, sim-time stamped).
using NavInput = helm::OwnNav;

enum class Role { kIdle, kLeader, kFollower };
const char* to_string(Role role);

/// Counts of received samples dropped by sanitising, by reason.
struct RejectCounters {
  std::uint64_t non_finite = 0;
  std::uint64_t out_of_range = 0;
  std::uint64_t bad_name = 0;
  std::uint64_t total() const { return non_finite + out_of_range + bad_name; }
};

struct AgentSnapshot {
  Role role = Role::kIdle;
  std::string target;
  std::string follower;
  int rank = 0;
  behaviours::ConvoyFollowState follow;
  helm::HelmDecision decision;
  frontseat::FrontseatOutput frontseat;
  bool halted = false;
  bool route_complete = false;  ///< leader: the waypoint behaviour finished
};

class Agent {
 public:
  Agent(const AgentParams& params, fleet::FleetPort& fleet);  ///< validates params

  /// One control step at now_s with the latest navigation; returns the thruster command.
  frontseat::ThrusterPair tick(double now_s, const NavInput& nav);

  const AgentSnapshot& snapshot() const { return snapshot_; }
  const RejectCounters& rejected() const { return rejected_; }
  const std::string& name() const { return params_.name; }
  const helm::Helm& helm() const { return helm_; }
  const auction::AuctionEngine& auction() const { return auction_; }
  /// Vehicles declared lost so far.
  std::vector<std::string> lost_peers() const;

 private:
  void handle(const fleet::FleetMessage& message);
  void lose_peer(const std::string& name);
  void check_silent_peers(double now_s);
  void apply(const auction::Assignment& won);
  void publish_periodic(double now_s, const NavInput& nav);
  std::string behaviour_states() const;

  AgentParams params_;
  fleet::FleetPort& fleet_;
  helm::Helm helm_;
  auction::AuctionEngine auction_;
  frontseat::Frontseat frontseat_;
  behaviours::BhvWaypoint* waypoint_ = nullptr;
  behaviours::BhvConvoyPd* convoy_pd_ = nullptr;
  behaviours::BhvConvoyBaseline* baseline_ = nullptr;
  behaviours::BhvCollisionAvoidance* avoid_ = nullptr;
  Role role_ = Role::kIdle;
  fleet::Task won_task_;  ///< the task this vehicle won (carries the route)
  bool halted_ = false;
  std::map<std::string, helm::Contact> contacts_;
  std::map<std::string, helm::Contact> lost_;  ///< lost vehicles, where they were last seen
  std::vector<helm::Contact> contact_list_;
  double last_node_report_s_ = -1e9;
  double last_status_s_ = -1e9;
  AgentSnapshot snapshot_;
  RejectCounters rejected_;
};

/// Sanitising of received samples (pure; used by every fleet adapter too). Each returns false
/// for a sample that must be dropped and bumps the matching counter.
bool valid_vehicle_name(const std::string& name);
bool sanitize(const fleet::FleetMessage& message, RejectCounters& counters);

}  // namespace convoy::agent
