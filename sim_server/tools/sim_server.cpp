// sim_server: every hull of a mission on one clock, over DDS. Steps the Heron physics in real
// time scaled by --warp, publishes each hull's navigation on the vehicle bus every control
// period and the sim clock on both networks, and applies each hull's newest thruster command.
// A hull whose commands are older than --stale-command-s (sim) gets zero thrust.
//
// Timing: navigation for sim time t goes out, then the server sleeps until the wall time of
// t + one control period and steps the physics over that period with the commands that came
// back, so an agent that answers within a period drives its hull exactly as in convoy_bench.
//
// With --state-file, a checkpoint of every hull is kept after each control step; a server
// started again with the same file (after it was killed) resumes from it at the time it last
// published, so the agents' clock goes on and nothing jumps. A finished run removes the file.
//
// The server alone knows where the hulls really are (a log knows where they said they were,
// and nothing of a hull whose agent died): it watches every pair's separation and reports the
// closest approach and the collisions in its stats line.

#include <CLI/CLI.hpp>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <exception>
#include <limits>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "convoy/common/data_files.h"
#include "convoy/common/process_cpu.h"
#include "convoy/common/separation_watch.h"
#include "convoy/common/shutdown.h"
#include "convoy/dds/network_emulation.h"
#include "convoy/dds/participant.h"
#include "convoy/dds/topics.h"
#include "convoy/dds/vehicle_bus.h"
#include "convoy/hull/hull_checkpoint.h"
#include "convoy/hull/hull_fleet.h"
#include "convoy/mission/mission_loader.h"
#include "convoy/mission/mission_options.h"
#include "convoy_typesPubSubTypes.h"

int main(int argc, char** argv) {
  CLI::App app{"Sim server: the Heron hulls of a mission on one clock, over DDS"};
  std::string mission_path = convoy::find_data_file("missions/stress_circuit.pbtxt");
  double warp = 10.0;
  double duration_s = -1.0;
  double stale_s = 1.0;
  bool quiet = false;
  int agents = 0;
  double wait_agents_s = 15.0;
  bool stop_when_complete = false;
  std::string state_file;
  convoy::dds::DdsOptions dds;
  app.add_option("--mission", mission_path, "mission file (protobuf text format)")
      ->capture_default_str();
  app.add_option("--warp", warp, "sim seconds per wall second")
      ->capture_default_str()
      ->check(CLI::Range(0.1, 1000.0));
  app.add_option("--duration-s", duration_s, "stop after this much sim time (default: mission's)")
      ->check(CLI::Range(1.0, 1e6));
  app.add_option("--stale-command-s", stale_s, "zero thrust for commands older than this (sim s)")
      ->capture_default_str()
      ->check(CLI::Range(0.05, 60.0));
  app.add_flag("--quiet", quiet, "no progress lines");
  app.add_option("--wait-agents-s", wait_agents_s,
                 "hold the clock at 0 until every hull's agent is connected, or this long (wall)")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 3600.0));
  app.add_option("--agents", agents, "total vehicles (extras placed as convoy_bench places them)")
      ->check(CLI::Range(2, 200));
  app.add_flag("--stop-when-complete", stop_when_complete,
               "stop 5 sim s after the leader reports its route complete");
  app.add_option("--state-file", state_file,
                 "checkpoint every hull here each control step; resume from it if it exists");
  convoy::dds::add_dds_options(app, dds);
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::fprintf(stderr, "sim_server: %s\n", e.what());
    return 2;
  }

  try {
    convoy::install_shutdown_handlers();
    convoy::mission::MissionOptions run_options;
    if (agents > 0) run_options.agents = agents;
    const convoy::mission::MissionConfig m =
        convoy::mission::apply_options(convoy::mission::load_mission(mission_path), run_options);
    if (duration_s < 0.0) duration_s = m.duration_s;
    for (const auto& v : m.vehicles) dds.fleet_vehicles.push_back(v.name);
    dds.default_identity("sim_server");
    const auto qos = convoy::dds::QosLibrary::load(
        dds, {convoy::dds::kRoleNavigation, convoy::dds::kRoleThrusterCommand,
              convoy::dds::kRoleSimClock});
    convoy::dds::Participant bus(qos, dds.bus_domain(), "sim_server");
    // The clock is never degraded; the emulation only names this participant to the others.
    const auto network =
        convoy::dds::NetworkEmulation::from_options(dds, convoy::network::kSimServerHost);
    convoy::dds::Participant fleet(qos, dds.fleet_domain(), "sim_server_clock", nullptr,
                                   network.get());
    std::vector<std::string> names;
    for (const auto& v : m.vehicles) names.push_back(v.name);
    convoy::dds::SimBusLink link(bus, names);
    convoy::dds::ClockWriter bus_clock(bus);
    convoy::dds::ClockWriter fleet_clock(fleet);
    eprosima::fastdds::dds::DataReader* status_reader = nullptr;
    if (stop_when_complete) {
      status_reader = fleet.reader(
          fleet.topic<convoy_idl::ConvoyStatusPubSubType>(convoy::dds::kConvoyStatusTopic),
          convoy::dds::kRoleConvoyStatus);
    }
    double complete_s = -1.0;

    convoy::EnvironmentParams env = m.environment;
    env.seed = m.seed;
    convoy::hull::HullFleet hulls(convoy::hull::HeronParams{}, env,
                                  convoy::hull::IntegratorParams{});
    for (const auto& v : m.vehicles) hulls.add_hull(v.x_m, v.y_m, v.heading_deg);
    const double dt = hulls.dt_s();
    const long steps_per_control =
        std::max(1L, static_cast<long>(std::lround(m.control_period_s / dt)));
    std::vector<double> last_command_s(names.size(), -1e9);
    std::vector<double> last_stamp_s(names.size(), -1e9);

    // The world a checkpoint belongs to: hulls and starts, environment, physics step.
    std::string world;
    for (const auto& v : m.vehicles) {
      world += v.name + " " + std::to_string(v.x_m) + " " + std::to_string(v.y_m) + " " +
               std::to_string(v.heading_deg) + "\n";
    }
    for (const double x :
         {env.current_east_mps, env.current_north_mps, env.wind_mean_speed_mps, env.wind_from_deg,
          env.gust_speed_std_mps, env.gust_direction_std_deg, env.gust_time_constant_s,
          env.air_density_kg_m3, dt, m.control_period_s}) {
      world += std::to_string(x) + " ";
    }
    world += std::to_string(env.seed);
    const std::uint64_t fingerprint = convoy::hull::checkpoint_fingerprint(world);
    std::uint64_t control_step = 0;
    double resumed_from_s = -1.0;
    double carried_min_separation_m = std::numeric_limits<double>::infinity();
    std::uint64_t carried_collisions = 0;  // before the resume
    std::unique_ptr<convoy::hull::CheckpointFile> checkpoint;
    if (!state_file.empty()) {
      if (const auto bytes = convoy::hull::CheckpointFile::read(state_file)) {
        const convoy::hull::HullCheckpoint c =
            convoy::hull::decode_checkpoint(*bytes, state_file, fingerprint, names.size());
        hulls.restore(c.steps, c.states, c.commands);
        control_step = c.control_step;
        carried_min_separation_m = c.min_separation_m;
        carried_collisions = c.collisions;
        resumed_from_s = hulls.time_s();
        // The commands held at the checkpoint are the hulls' newest.
        std::fill(last_command_s.begin(), last_command_s.end(), hulls.time_s());
        std::fprintf(stderr, "sim_server: resumed from %s at t = %.1f s (control step %llu)\n",
                     state_file.c_str(), hulls.time_s(),
                     static_cast<unsigned long long>(control_step));
      }
      checkpoint = std::make_unique<convoy::hull::CheckpointFile>(state_file);
    }

    convoy::SeparationWatch separation(names, convoy::kCollisionDistanceM);
    std::vector<convoy::Point2> positions(names.size());
    auto publish = [&](std::uint64_t step) {
      const double t = hulls.time_s();
      for (std::size_t i = 0; i < names.size(); ++i) {
        positions[i] = {hulls.state(i).x_m, hulls.state(i).y_m};
      }
      separation.add(t, positions);
      for (std::size_t i = 0; i < names.size(); ++i) {
        const convoy::hull::HullState& s = hulls.state(i);
        const convoy::hull::HullKinematics k = hulls.kinematics(i);
        link.publish_nav(
            i, {s.x_m, s.y_m, k.heading_deg, k.speed_over_ground_mps, k.yaw_rate_degps, t},
            k.course_over_ground_deg);
      }
      bus_clock.publish(t, warp, step);
      if (network) network->set_clock(t, warp);
      // The fleet needs the clock for stamps, not for control: 2 Hz is plenty, and each
      // sample wakes every ground station.
      if (step % 5 == 0) fleet_clock.publish(t, warp, step);
    };

    if (!quiet) {
      std::fprintf(stderr,
                   "sim_server: %zu hulls, warp %.1f, control period %.3f s, domains %d/%d\n",
                   names.size(), warp, m.control_period_s, dds.fleet_domain(), dds.bus_domain());
    }
    // Discovery takes a moment: hold the clock until the agents are there (a vehicle that
    // comes later simply finds the clock running).
    const auto wait_until = std::chrono::steady_clock::now() +
                            std::chrono::milliseconds(static_cast<long>(wait_agents_s * 1000));
    std::size_t connected = 0;
    const auto second_server = [&] {
      if (!bus.name_conflict() && !fleet.name_conflict()) return false;
      std::fprintf(stderr,
                   "sim_server: another sim_server is live on domains %d/%d and started first: "
                   "a second fleet on these domains? (give each its own --domain)\n",
                   dds.fleet_domain(), dds.bus_domain());
      return true;
    };
    while (!convoy::shutdown_requested() && std::chrono::steady_clock::now() < wait_until) {
      if (second_server()) return 2;
      connected = 0;
      for (std::size_t i = 0; i < names.size(); ++i) connected += link.connected(i) ? 1 : 0;
      if (connected == names.size()) break;
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    if (!quiet || connected < names.size()) {
      std::fprintf(stderr, "sim_server: %zu of %zu agents connected; clock starts\n", connected,
                   names.size());
    }
    // Give the agents' other participant (the fleet) the same moment to find its peers.
    if (connected > 0) std::this_thread::sleep_for(std::chrono::milliseconds(300));
    // Agents of a running fleet connect at once: the other server must not see a clock from us.
    if (second_server()) return 2;
    const auto wall_start = std::chrono::steady_clock::now();
    const double start_s = hulls.time_s();
    const double control_period_wall_s = m.control_period_s / warp;
    double max_behind_s = 0.0;
    std::uint64_t late_steps = 0;
    const auto save = [&] {
      if (!checkpoint) return;
      convoy::hull::HullCheckpoint c =
          convoy::hull::take_checkpoint(hulls, fingerprint, control_step);
      c.min_separation_m =
          std::min(carried_min_separation_m, separation.summary().min_separation_m);
      c.collisions =
          carried_collisions + static_cast<std::uint64_t>(separation.summary().collisions);
      checkpoint->write(c);
    };
    // The checkpoint first: a server killed between the two then resumes at a time no agent
    // saw yet, never at one before the newest navigation it published.
    save();
    publish(control_step);
    double next_report_s = 60.0 * (std::floor(start_s / 60.0) + 1.0);
    while (!convoy::shutdown_requested() && hulls.time_s() < duration_s) {
      const double next_s = hulls.time_s() + static_cast<double>(steps_per_control) * dt;
      const auto due = wall_start + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                        std::chrono::duration<double>((next_s - start_s) / warp));
      std::this_thread::sleep_until(due);
      const double now_s = hulls.time_s();
      for (const convoy::dds::HullCommand& c : link.take_commands()) {
        if (c.stamp_s < last_stamp_s[c.index]) continue;  // out of order
        last_stamp_s[c.index] = c.stamp_s;
        last_command_s[c.index] = now_s;
        hulls.set_command(c.index, {c.left_pct, c.right_pct});
      }
      for (std::size_t i = 0; i < names.size(); ++i) {
        if (now_s - last_command_s[i] > stale_s) hulls.set_command(i, {0.0, 0.0});
      }
      for (long s = 0; s < steps_per_control; ++s) hulls.step();
      if (control_step % 10 == 0 && second_server()) return 2;
      ++control_step;
      save();
      publish(control_step);
      // Behind the clock: the step went out later than it was due by more than a control
      // period (the server cannot keep up at this warp and fleet size).
      const double behind_s =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - due).count();
      max_behind_s = std::max(max_behind_s, behind_s);
      if (behind_s > control_period_wall_s) ++late_steps;
      if (status_reader != nullptr && complete_s < 0.0 && control_step % 10 == 0) {
        for (const auto& st : convoy::dds::take_all<convoy_idl::ConvoyStatus>(status_reader)) {
          if (st.route_complete()) complete_s = hulls.time_s();
        }
      }
      if (complete_s >= 0.0 && hulls.time_s() - complete_s >= 5.0) break;
      if (!quiet && hulls.time_s() >= next_report_s) {
        next_report_s += 60.0;
        std::fprintf(stderr, "sim_server: t = %.0f s\n", hulls.time_s());
      }
    }
    const double wall_s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
    for (const auto& e : separation.summary().collision_events) {
      std::fprintf(stderr, "sim_server: collision of %s and %s at t = %.1f-%.1f s, %.2f m apart\n",
                   e.a.c_str(), e.b.c_str(), e.start_s, e.end_s, e.min_separation_m);
    }
    const bool finished = hulls.time_s() >= duration_s || complete_s >= 0.0;
    if (checkpoint && finished) {
      checkpoint.reset();
      std::remove(state_file.c_str());  // the run is over: a new start is a new run
    }
    std::fprintf(
        stderr,
        "sim_server: stats sim_s=%.1f wall_s=%.2f cpu_s=%.3f rejected_commands=%llu "
        "write_failures=%llu resumed_from_s=%.1f min_separation_m=%.2f collisions=%llu "
        "late_steps=%llu max_behind_s=%.3f%s%s\n",
        hulls.time_s(), wall_s, convoy::process_cpu_seconds(),
        static_cast<unsigned long long>(link.rejected()),
        static_cast<unsigned long long>(link.write_failures() + bus_clock.write_failures() +
                                        fleet_clock.write_failures() +
                                        (checkpoint ? checkpoint->write_failures() : 0)),
        resumed_from_s, std::min(carried_min_separation_m, separation.summary().min_separation_m),
        static_cast<unsigned long long>(carried_collisions) +
            static_cast<unsigned long long>(separation.summary().collisions),
        static_cast<unsigned long long>(late_steps), max_behind_s, network ? " " : "",
        network ? network->stats().c_str() : "");
  } catch (const std::exception& e) {
    std::fprintf(stderr, "sim_server: %s\n", e.what());
    return 1;
  }
  return 0;
}
