#include "convoy/dds/wire.h"

namespace convoy::dds {

namespace {

convoy_idl::Role role_to_wire(fleet::Role role) {
  switch (role) {
    case fleet::Role::kIdle: return convoy_idl::ROLE_IDLE;
    case fleet::Role::kLeader: return convoy_idl::ROLE_LEADER;
    case fleet::Role::kFollower: return convoy_idl::ROLE_FOLLOWER;
    case fleet::Role::kReturning: return convoy_idl::ROLE_RETURNING;
  }
  return convoy_idl::ROLE_IDLE;
}

std::optional<fleet::Role> role_from_wire(convoy_idl::Role role) {
  switch (role) {
    case convoy_idl::ROLE_IDLE: return fleet::Role::kIdle;
    case convoy_idl::ROLE_LEADER: return fleet::Role::kLeader;
    case convoy_idl::ROLE_FOLLOWER: return fleet::Role::kFollower;
    case convoy_idl::ROLE_RETURNING: return fleet::Role::kReturning;
  }
  return std::nullopt;
}

}  // namespace

convoy_idl::TrajectoryPoint to_wire(const fleet::TrajectoryPoint& m) {
  convoy_idl::TrajectoryPoint w;
  w.sender(m.sender);
  w.recipient(m.recipient);
  w.convoy_id(m.convoy_id);
  w.seq(m.seq);
  w.x_m(m.x_m);
  w.y_m(m.y_m);
  w.seed_time_s(m.seed_time_s);
  w.speed_mps(m.speed_mps);
  w.heading_deg(m.heading_deg);
  w.turn_rate_degps(m.turn_rate_degps);
  return w;
}

fleet::TrajectoryPoint from_wire(const convoy_idl::TrajectoryPoint& w) {
  return fleet::TrajectoryPoint{
      w.sender(), w.recipient(),   w.convoy_id(), w.seq(),         w.x_m(),
      w.y_m(),    w.seed_time_s(), w.speed_mps(), w.heading_deg(), w.turn_rate_degps()};
}

convoy_idl::NeighbourError to_wire(const fleet::NeighbourError& m) {
  convoy_idl::NeighbourError w;
  w.vehicle(m.vehicle);
  w.rank(m.rank);
  w.range_error_m(m.range_error_m);
  w.speed_error_mps(m.speed_error_mps);
  w.stamp_s(m.stamp_s);
  return w;
}

fleet::NeighbourError from_wire(const convoy_idl::NeighbourError& w) {
  return fleet::NeighbourError{w.vehicle(), w.rank(), w.range_error_m(), w.speed_error_mps(),
                               w.stamp_s()};
}

convoy_idl::NodeReport to_wire(const fleet::NodeReport& m) {
  convoy_idl::NodeReport w;
  w.vehicle(m.vehicle);
  w.x_m(m.x_m);
  w.y_m(m.y_m);
  w.heading_deg(m.heading_deg);
  w.speed_mps(m.speed_mps);
  w.stamp_s(m.stamp_s);
  w.role(role_to_wire(m.role));
  return w;
}

std::optional<fleet::NodeReport> from_wire(const convoy_idl::NodeReport& w) {
  const std::optional<fleet::Role> role = role_from_wire(w.role());
  if (!role) return std::nullopt;
  return fleet::NodeReport{w.vehicle(),   w.x_m(),     w.y_m(), w.heading_deg(),
                           w.speed_mps(), w.stamp_s(), *role};
}

convoy_idl::Task to_wire(const fleet::Task& m) {
  convoy_idl::Task w;
  w.task_id(m.task_id);
  w.kind(m.kind == fleet::TaskKind::kWaypoint ? convoy_idl::TASK_WAYPOINT
                                              : convoy_idl::TASK_CONVOY);
  w.issuer(m.issuer);
  w.posted_s(m.posted_s);
  std::vector<convoy_idl::Point2D> points;
  points.reserve(m.points.size());
  for (const Point2& p : m.points) {
    convoy_idl::Point2D q;
    q.x_m(p.x_m);
    q.y_m(p.y_m);
    points.push_back(q);
  }
  w.points(std::move(points));
  w.laps(m.laps);
  w.speed_mps(m.speed_mps);
  w.target(m.target);
  w.target_x_m(m.target_x_m);
  w.target_y_m(m.target_y_m);
  w.chain(m.chain);
  return w;
}

fleet::Task from_wire(const convoy_idl::Task& w) {
  fleet::Task m;
  m.task_id = w.task_id();
  m.kind =
      w.kind() == convoy_idl::TASK_WAYPOINT ? fleet::TaskKind::kWaypoint : fleet::TaskKind::kConvoy;
  m.issuer = w.issuer();
  m.posted_s = w.posted_s();
  m.points.reserve(w.points().size());
  for (const auto& p : w.points()) m.points.push_back({p.x_m(), p.y_m()});
  m.laps = w.laps();
  m.speed_mps = w.speed_mps();
  m.target = w.target();
  m.target_x_m = w.target_x_m();
  m.target_y_m = w.target_y_m();
  m.chain = w.chain();
  return m;
}

convoy_idl::Bid to_wire(const fleet::Bid& m) {
  convoy_idl::Bid w;
  w.task_id(m.task_id);
  w.bidder(m.bidder);
  w.cost_m(m.cost_m);
  w.stamp_s(m.stamp_s);
  return w;
}

fleet::Bid from_wire(const convoy_idl::Bid& w) {
  return fleet::Bid{w.task_id(), w.bidder(), w.cost_m(), w.stamp_s()};
}

convoy_idl::ConvoyStatus to_wire(const fleet::ConvoyStatus& m) {
  convoy_idl::ConvoyStatus w;
  w.vehicle(m.vehicle);
  w.role(role_to_wire(m.role));
  w.target(m.target);
  w.rank(m.rank);
  w.queue_length(m.queue_length);
  w.range_error_m(m.range_error_m);
  w.speed_error_mps(m.speed_error_mps);
  w.desired_speed_mps(m.desired_speed_mps);
  w.desired_heading_deg(m.desired_heading_deg);
  w.in_range(m.in_range);
  w.behaviours(m.behaviours);
  w.stamp_s(m.stamp_s);
  w.peers_heard(m.peers_heard);
  switch (m.activity) {
    case fleet::Activity::kIdle: w.activity(convoy_idl::ACTIVITY_IDLE); break;
    case fleet::Activity::kLeading: w.activity(convoy_idl::ACTIVITY_LEADING); break;
    case fleet::Activity::kJoining: w.activity(convoy_idl::ACTIVITY_JOINING); break;
    case fleet::Activity::kConvoying: w.activity(convoy_idl::ACTIVITY_CONVOYING); break;
    case fleet::Activity::kReturning: w.activity(convoy_idl::ACTIVITY_RETURNING); break;
    case fleet::Activity::kHome: w.activity(convoy_idl::ACTIVITY_HOME); break;
  }
  w.halted(m.halted);
  w.last_command_id(m.last_command_id);
  w.route_complete(m.route_complete);
  return w;
}

std::optional<fleet::ConvoyStatus> from_wire(const convoy_idl::ConvoyStatus& w) {
  fleet::ConvoyStatus m;
  switch (w.activity()) {
    case convoy_idl::ACTIVITY_IDLE: m.activity = fleet::Activity::kIdle; break;
    case convoy_idl::ACTIVITY_LEADING: m.activity = fleet::Activity::kLeading; break;
    case convoy_idl::ACTIVITY_JOINING: m.activity = fleet::Activity::kJoining; break;
    case convoy_idl::ACTIVITY_CONVOYING: m.activity = fleet::Activity::kConvoying; break;
    case convoy_idl::ACTIVITY_RETURNING: m.activity = fleet::Activity::kReturning; break;
    case convoy_idl::ACTIVITY_HOME: m.activity = fleet::Activity::kHome; break;
    default: return std::nullopt;
  }
  m.halted = w.halted();
  m.last_command_id = w.last_command_id();
  m.route_complete = w.route_complete();
  m.vehicle = w.vehicle();
  const std::optional<fleet::Role> role = role_from_wire(w.role());
  if (!role) return std::nullopt;
  m.role = *role;
  m.target = w.target();
  m.rank = w.rank();
  m.queue_length = w.queue_length();
  m.range_error_m = w.range_error_m();
  m.speed_error_mps = w.speed_error_mps();
  m.desired_speed_mps = w.desired_speed_mps();
  m.desired_heading_deg = w.desired_heading_deg();
  m.in_range = w.in_range();
  m.behaviours = w.behaviours();
  m.stamp_s = w.stamp_s();
  m.peers_heard = w.peers_heard();
  return m;
}

convoy_idl::GroundCommand to_wire(const fleet::GroundCommand& m, const std::string& issuer) {
  convoy_idl::GroundCommand w;
  switch (m.kind) {
    case fleet::GroundCommandKind::kHalt: w.kind(convoy_idl::COMMAND_HALT); break;
    case fleet::GroundCommandKind::kResume: w.kind(convoy_idl::COMMAND_RESUME); break;
    case fleet::GroundCommandKind::kReturn: w.kind(convoy_idl::COMMAND_RETURN); break;
  }
  w.issuer(issuer);
  w.stamp_s(m.stamp_s);
  w.command_id(m.command_id);
  w.vehicle(m.vehicle);
  return w;
}

std::optional<fleet::GroundCommand> from_wire(const convoy_idl::GroundCommand& w) {
  fleet::GroundCommand m;
  switch (w.kind()) {
    case convoy_idl::COMMAND_HALT: m.kind = fleet::GroundCommandKind::kHalt; break;
    case convoy_idl::COMMAND_RESUME: m.kind = fleet::GroundCommandKind::kResume; break;
    case convoy_idl::COMMAND_RETURN: m.kind = fleet::GroundCommandKind::kReturn; break;
    default: return std::nullopt;
  }
  m.stamp_s = w.stamp_s();
  m.command_id = w.command_id();
  m.vehicle = w.vehicle();
  return m;
}

convoy_idl::NavigationState nav_to_wire(const std::string& vehicle, const NavState& nav,
                                        double course_over_ground_deg) {
  convoy_idl::NavigationState w;
  w.vehicle(vehicle);
  w.x_m(nav.x_m);
  w.y_m(nav.y_m);
  w.heading_deg(nav.heading_deg);
  w.speed_over_ground_mps(nav.speed_mps);
  w.course_over_ground_deg(course_over_ground_deg);
  w.yaw_rate_degps(nav.yaw_rate_degps);
  w.stamp_s(nav.stamp_s);
  return w;
}

NavState nav_from_wire(const convoy_idl::NavigationState& w) {
  return NavState{
      w.x_m(),    w.y_m(), w.heading_deg(), w.speed_over_ground_mps(), w.yaw_rate_degps(),
      w.stamp_s()};
}

convoy_idl::ThrusterCommand thrust_to_wire(const std::string& vehicle,
                                           const frontseat::ThrusterPair& cmd, double stamp_s) {
  convoy_idl::ThrusterCommand w;
  w.vehicle(vehicle);
  w.left_pct(cmd.left_pct);
  w.right_pct(cmd.right_pct);
  w.stamp_s(stamp_s);
  return w;
}

}  // namespace convoy::dds
