#include "convoy/runner/convoy_run.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <map>
#include <memory>

#include "convoy/agent/agent.h"
#include "convoy/common/angles.h"
#include "convoy/common/seeded_rng.h"
#include "convoy/common/validation.h"
#include "convoy/hull/hull_fleet.h"
#include "convoy/network/impairment.h"

namespace convoy::runner {

ScheduledCommand parse_scheduled_command(const std::string& text, const std::string& key) {
  const auto fail = [&](const std::string& rule) -> ScheduledCommand {
    throw ConfigError(key + " = " + quote_value(text) + ": " + rule);
  };
  const std::size_t at = text.find('@');
  if (at == std::string::npos) return fail("expected KIND@T or KIND@T:VEHICLE");
  const std::string kind = text.substr(0, at);
  ScheduledCommand c;
  if (kind == "halt") {
    c.command.kind = fleet::GroundCommandKind::kHalt;
  } else if (kind == "resume") {
    c.command.kind = fleet::GroundCommandKind::kResume;
  } else if (kind == "return") {
    c.command.kind = fleet::GroundCommandKind::kReturn;
  } else {
    return fail("unknown command " + quote_value(kind) + " (known: halt, resume, return)");
  }
  const std::size_t colon = text.find(':', at);
  const std::string time = text.substr(at + 1, colon == std::string::npos ? colon : colon - at - 1);
  char* end = nullptr;
  c.at_s = std::strtod(time.c_str(), &end);
  if (time.empty() || end != time.c_str() + time.size() || !std::isfinite(c.at_s) || c.at_s < 0.0) {
    return fail("time " + quote_value(time) + " must be a number of sim seconds >= 0");
  }
  if (colon != std::string::npos) {
    c.command.vehicle = text.substr(colon + 1);
    if (!fleet::valid_vehicle_name(c.command.vehicle)) {
      return fail("vehicle " + quote_value(c.command.vehicle) + " is not a vehicle name");
    }
  }
  return c;
}

ScheduledFailure parse_scheduled_failure(const std::string& text, const std::string& key) {
  const std::size_t at = text.find('@');
  if (at == std::string::npos) {
    throw ConfigError(key + " = " + quote_value(text) + ": expected VEHICLE@T");
  }
  ScheduledFailure f;
  f.vehicle = text.substr(0, at);
  if (!fleet::valid_vehicle_name(f.vehicle)) {
    throw ConfigError(key + " = " + quote_value(text) + ": vehicle " + quote_value(f.vehicle) +
                      " is not a vehicle name");
  }
  const std::string time = text.substr(at + 1);
  char* end = nullptr;
  f.at_s = std::strtod(time.c_str(), &end);
  if (time.empty() || end != time.c_str() + time.size() || !std::isfinite(f.at_s) || f.at_s < 0.0) {
    throw ConfigError(key + " = " + quote_value(text) + ": time " + quote_value(time) +
                      " must be a number of sim seconds >= 0");
  }
  return f;
}

namespace {

// The bus endpoint that plays the ground station.
constexpr const char* kGsEndpoint = "gs";

// One leader, every other vehicle a convoying follower within its in-range tolerance.
bool convoy_together(const std::vector<std::unique_ptr<agent::Agent>>& agents,
                     const std::vector<double>& tolerance_m) {
  int leaders = 0;
  for (std::size_t i = 0; i < agents.size(); ++i) {
    const agent::AgentSnapshot& sn = agents[i]->snapshot();
    if (sn.role == agent::Role::kLeader) {
      ++leaders;
    } else if (sn.activity != fleet::Activity::kConvoying ||
               std::abs(sn.follow.range_error_m) > tolerance_m[i]) {
      return false;
    }
  }
  return leaders == 1;
}

// For every heal of a phase with a cut rule (each repeat of it), the rejoin time.
std::vector<Rejoin> rejoin_times(const network::Scenario& scenario,
                                 const std::vector<std::pair<double, bool>>& together,
                                 double end_s) {
  std::vector<double> heals;
  for (const network::Phase& phase : scenario.phases) {
    const bool cuts = std::any_of(phase.rules.begin(), phase.rules.end(),
                                  [](const network::LinkRule& r) { return r.cut; });
    if (!cuts || phase.duration_s <= 0.0) continue;
    for (double start = phase.start_s; start < end_s; start += phase.period_s) {
      if (phase.until_s > 0.0 && start >= phase.until_s) break;
      if (start + phase.duration_s < end_s) heals.push_back(start + phase.duration_s);
      if (phase.period_s <= 0.0) break;
    }
  }
  std::sort(heals.begin(), heals.end());
  std::vector<Rejoin> out;
  for (const double heal_s : heals) {
    Rejoin r;
    r.heal_s = heal_s;
    std::optional<double> since;
    for (const auto& [t, ok] : together) {
      if (t < heal_s) continue;
      if (!ok) {
        since.reset();
      } else if (!since) {
        since = t;
      } else if (t - *since >= kRejoinHoldS) {
        r.back_after_s = *since - heal_s;
        break;
      }
    }
    out.push_back(r);
  }
  return out;
}

void record_decisions(double t_s, const std::vector<std::unique_ptr<agent::Agent>>& agents,
                      std::vector<DecisionSample>& out) {
  for (const auto& a : agents) {
    const agent::AgentSnapshot& sn = a->snapshot();
    DecisionSample d;
    d.t_s = t_s;
    d.vehicle = a->name();
    d.role = sn.role;
    d.activity = sn.activity;
    d.halted = sn.halted;
    d.target = sn.target;
    d.follower = sn.follower;
    d.rank = sn.rank;
    d.follow_valid = sn.role == agent::Role::kFollower && sn.follow.valid;
    if (d.follow_valid) {
      d.queue_length = sn.follow.queue_length;
      d.range_along_m = sn.follow.range_along_m;
      d.range_error_m = sn.follow.range_error_m;
      d.convoy_course_deg = sn.follow.desired_course_deg;
      d.convoy_speed_mps = sn.follow.desired_speed_mps;
    }
    d.helm_course_deg = sn.decision.course_deg;
    d.helm_speed_mps = sn.decision.speed_mps;
    d.commanded_course_deg = sn.commanded_course_deg;
    d.commanded_speed_mps = sn.commanded_speed_mps;
    d.crab_deg = sn.frontseat.crab_deg;
    d.guard_slowed = sn.guard_slowed;
    d.guard_turned = sn.guard_turned;
    d.guard_pivot = sn.guard_pivot;
    d.objectives = sn.decision.objectives;
    if (sn.decision.all_stop) d.all_stop_reason = sn.decision.all_stop_reason;
    out.push_back(std::move(d));
  }
}

}  // namespace

RunResult run_convoy(const mission::MissionConfig& mission_in, const RunOptions& options) {
  const auto wall_start = std::chrono::steady_clock::now();
  const mission::MissionConfig m = mission::apply_options(mission_in, options);

  hull::HullFleet hulls(hull::HeronParams{}, m.environment, hull::IntegratorParams{});
  fleet::MemoryBus bus(m.comms, m.seed);
  std::vector<std::unique_ptr<agent::Agent>> agents;
  std::vector<fleet::FleetPort*> ports;
  for (const auto& v : m.vehicles) {
    const std::size_t index = hulls.add_hull(v.x_m, v.y_m, v.heading_deg);
    fleet::FleetPort& port = bus.connect(v.name, [&hulls, index] {
      const hull::HullState& s = hulls.state(index);
      return std::optional<std::pair<double, double>>({s.x_m, s.y_m});
    });
    ports.push_back(&port);
    agents.push_back(std::make_unique<agent::Agent>(mission::agent_params_for(m, v.name), port));
  }
  fleet::FleetPort& gs = bus.connect(kGsEndpoint);
  // One impairment per endpoint: it judges what the endpoint receives and shapes what it sends.
  std::map<std::string, std::unique_ptr<network::Impairment>> impairments;
  if (options.network) {
    for (const auto& v : m.vehicles) {
      impairments[v.name] = std::make_unique<network::Impairment>(*options.network, v.name);
    }
    impairments[kGsEndpoint] =
        std::make_unique<network::Impairment>(*options.network, network::kGroundStationHost);
    bus.set_link_model([&impairments](const std::string& from, const std::string& to,
                                      std::size_t bytes, double now_s) {
      const auto host = [](const std::string& endpoint) {
        return endpoint == kGsEndpoint ? std::string(network::kGroundStationHost) : endpoint;
      };
      fleet::LinkFate fate;
      const std::optional<double> leaves_s = impairments.at(from)->on_send(now_s, now_s, bytes);
      if (!leaves_s) {
        fate.copies = 0;
        return fate;
      }
      const network::ReceiveVerdict v =
          impairments.at(to)->on_receive(host(from), now_s, *leaves_s, bytes);
      fate.copies = v.fate == network::ReceiveVerdict::Fate::kDelivered ? v.copies : 0;
      fate.deliver_s = v.deliver_s;
      return fate;
    });
  }

  fleet::Task task;
  task.task_id = 1;
  task.kind = fleet::TaskKind::kWaypoint;
  task.issuer = "gs";
  task.points = m.waypoint.points;
  task.laps = m.waypoint.laps;
  task.speed_mps = m.waypoint.speed_mps;

  const double dt = hulls.dt_s();
  const int control_every = std::max(1, static_cast<int>(std::lround(m.control_period_s / dt)));
  const int sample_every = std::max(1, static_cast<int>(std::lround(options.sample_period_s / dt)));
  const long max_steps = std::lround(m.duration_s / dt);
  std::vector<metrics::VehicleTrack> tracks(m.vehicles.size());
  std::vector<DecisionSample> decisions;
  for (std::size_t i = 0; i < tracks.size(); ++i) tracks[i].name = m.vehicles[i].name;

  std::vector<ScheduledCommand> commands = options.commands;
  std::stable_sort(commands.begin(), commands.end(),
                   [](const auto& a, const auto& b) { return a.at_s < b.at_s; });
  for (std::size_t i = 0; i < commands.size(); ++i) {
    if (commands[i].command.command_id == 0) {
      commands[i].command.command_id = static_cast<std::uint32_t>(i + 1);
    }
  }
  std::size_t next_command = 0;
  std::vector<double> dies_at_s(m.vehicles.size(), std::numeric_limits<double>::infinity());
  for (const ScheduledFailure& f : options.failures) {
    const auto it = std::find_if(m.vehicles.begin(), m.vehicles.end(),
                                 [&](const auto& v) { return v.name == f.vehicle; });
    if (it == m.vehicles.end()) {
      throw ConfigError("failure: " + quote_value(f.vehicle) + " is not a vehicle of the mission");
    }
    auto& at = dies_at_s[static_cast<std::size_t>(it - m.vehicles.begin())];
    at = std::min(at, f.at_s);
  }

  // Whether the convoy was together at each sample (for the rejoin times).
  std::vector<double> in_range_tolerance_m;
  for (const auto& v : m.vehicles) {
    in_range_tolerance_m.push_back(mission::agent_params_for(m, v.name).in_range_tolerance_m);
  }
  std::vector<std::pair<double, bool>> together;

  double task_sent_s = -1.0;
  double route_done_s = -1.0;
  long step = 0;
  for (; step <= max_steps; ++step) {
    const double t = static_cast<double>(step) * dt;
    if (step % control_every == 0) {
      if (t >= m.task_time_s &&
          (task_sent_s < 0.0 || (t - task_sent_s >= m.auction.rebid_period_s &&
                                 t < task.posted_s + m.auction.bid_window_s))) {
        if (task_sent_s < 0.0) task.posted_s = t;
        task_sent_s = t;
        gs.publish(task);
      }
      for (; next_command < commands.size() && commands[next_command].at_s <= t; ++next_command) {
        fleet::GroundCommand c = commands[next_command].command;
        c.stamp_s = t;
        gs.publish(c);
      }
      bus.advance_to(t);
      gs.take_inbox();
      for (std::size_t i = 0; i < agents.size(); ++i) {
        if (t < m.vehicles[i].start_s || t >= dies_at_s[i]) {
          // Not online yet, or dead: hears nothing, says nothing, drives nothing.
          ports[i]->take_inbox();
          if (t >= dies_at_s[i]) hulls.set_command(i, {0.0, 0.0});
          continue;
        }
        const hull::HullKinematics k = hulls.kinematics(i);
        const hull::HullState& s = hulls.state(i);
        const agent::NavInput nav{
            s.x_m, s.y_m, k.heading_deg, k.speed_over_ground_mps, k.yaw_rate_degps, t};
        const frontseat::ThrusterPair cmd = agents[i]->tick(t, nav);
        hulls.set_command(i, {cmd.left_pct, cmd.right_pct});
        if (route_done_s < 0.0 && agents[i]->snapshot().route_complete) route_done_s = t;
      }
    }
    if (t >= m.task_time_s && step % sample_every == 0) {
      for (std::size_t i = 0; i < agents.size(); ++i) {
        const hull::HullKinematics k = hulls.kinematics(i);
        const hull::HullState& s = hulls.state(i);
        tracks[i].samples.push_back({t, s.x_m, s.y_m, k.heading_deg, k.speed_over_ground_mps});
      }
      if (options.record_decisions) record_decisions(t, agents, decisions);
      if (options.network) together.emplace_back(t, convoy_together(agents, in_range_tolerance_m));
    }
    // The mission ends with the leader's route.
    if (route_done_s >= 0.0 && !options.run_full_duration) break;
    if (options.progress && step % 5000 == 0) {
      options.progress(static_cast<double>(step) / static_cast<double>(max_steps));
    }
    hulls.step();
  }
  if (options.progress) options.progress(1.0);

  RunResult r;
  r.policy = m.policy;
  r.agents = static_cast<int>(m.vehicles.size());
  r.seed = m.seed;
  r.ideal_range_m = m.policy == behaviours::Policy::kBaseline ? m.baseline.ideal_range_m
                                                              : m.convoy_pd.ideal_range_m;
  r.sim_seconds = hulls.time_s();
  for (const auto& a : agents) {
    if (a->auction().chain().size() > r.chain.size()) r.chain = a->auction().chain();
    r.rejected_samples += a->rejected().total();
  }
  r.convoy_formed = r.chain.size() == agents.size();
  for (const auto& a : agents) r.convoy_formed &= a->auction().chain() == r.chain;

  // Tracks in chain order, vehicles outside the chain after it.
  for (const std::string& name : r.chain) {
    for (auto& t : tracks) {
      if (t.name == name) r.tracks.push_back(t);
    }
  }
  for (auto& t : tracks) {
    if (std::find(r.chain.begin(), r.chain.end(), t.name) == r.chain.end()) r.tracks.push_back(t);
  }
  if (r.chain.size() >= 2 && !r.tracks.front().samples.empty()) {
    metrics::MetricsParams mp;
    mp.ideal_range_m = r.ideal_range_m;
    const std::vector<metrics::VehicleTrack> ordered(
        r.tracks.begin(), r.tracks.begin() + static_cast<std::ptrdiff_t>(r.chain.size()));
    r.metrics = metrics::compute_convoy_metrics(ordered, mp);
  }
  // Every hull can collide, in the convoy or not (a returned vehicle, one that never joined).
  if (r.tracks.size() >= 2 && !r.tracks.front().samples.empty()) {
    metrics::SeparationSummary sep =
        metrics::measure_separation(r.tracks, metrics::MetricsParams{}.collision_distance_m);
    r.metrics.min_separation_m = sep.min_separation_m;
    r.metrics.collisions = sep.collisions;
    r.metrics.collision_events = std::move(sep.collision_events);
  }
  r.decisions = std::move(decisions);
  if (options.network) r.rejoins = rejoin_times(*options.network, together, r.sim_seconds);
  r.bus = bus.counters();
  r.wall_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  return r;
}

}  // namespace convoy::runner
