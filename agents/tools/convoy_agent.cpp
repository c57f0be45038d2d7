// convoy_agent: one vehicle of the convoy as its own pair of DDS participants — fleet network
// (points, neighbour errors, node reports, tasks, bids, status, ground commands) and vehicle
// bus (its hull's navigation in, thruster commands out). The autonomy is the same Agent as in
// convoy_bench; it ticks once per navigation sample, on the sim server's clock.
//
// Navigation that stops (the sim server or the hull's sensors gone) leaves the frontseat alone
// in charge: once the input is stale it commands zero thrust, sent on while the silence lasts,
// and the autonomy carries on where it stopped when navigation comes back (a sim server
// resumed from its checkpoint). A clock that comes back earlier than it stopped is a new sim
// run: the agent starts afresh, as a new process under its own name.

#include <unistd.h>
#include <CLI/CLI.hpp>
#include <chrono>
#include <condition_variable>
#include <mutex>
#include <optional>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <exception>
#include <string>

#include "convoy/agent/agent.h"
#include "convoy/common/data_files.h"
#include "convoy/common/process_cpu.h"
#include "convoy/common/shutdown.h"
#include "convoy/dds/dds_fleet_port.h"
#include "convoy/dds/network_emulation.h"
#include "convoy/dds/static_discovery.h"
#include "convoy/dds/topics.h"
#include "convoy/dds/vehicle_bus.h"
#include "convoy/mission/mission_loader.h"
#include "convoy/mission/mission_options.h"

namespace {

/// run()'s answer when the sim clock has gone back (a new sim run): main() starts this
/// program afresh, after every participant has left the domain cleanly.
constexpr int kStartAfresh = -1;
/// Wall time without navigation that is a stall of this machine, not a lost sensor.
constexpr double kHiccupWallS = 0.5;
/// How often (wall) the loop looks for silence and for the end of the run while the ticks run
/// on the DDS thread that receives navigation.
constexpr int kLoopWakeMs = 200;
/// Secured: wall time after which a participant that has heard no sim server, or no other
/// vehicle while the clock runs, starts afresh. Fast DDS 2.9.1 never restarts a DDS-Security
/// handshake that went wrong while both participants live; new participants (new GUIDs)
/// handshake anew.
constexpr double kHandshakeWatchdogWallS = 20.0;

int run(int argc, char** argv) {
  CLI::App app{"One convoy vehicle as a DDS participant"};
  std::string name;
  std::string mission_path = convoy::find_data_file("missions/stress_circuit.pbtxt");
  std::string policy;
  bool verbose = false;
  int agents = 0;
  double exit_idle_s = 0.0;
  convoy::dds::DdsOptions dds;
  app.add_option("--name", name, "vehicle name (one of the mission's vehicles)")->required();
  app.add_option("--mission", mission_path, "mission file (protobuf text format)")
      ->capture_default_str();
  app.add_option("--policy", policy, "baseline, pd or pd_psc (default: the mission's)")
      ->check(CLI::IsMember({"baseline", "pd", "pd_psc"}));
  app.add_flag("--verbose", verbose, "log role changes");
  app.add_option("--agents", agents, "total vehicles (extras placed as convoy_bench places them)")
      ->check(CLI::Range(2, 200));
  app.add_option("--exit-after-idle-s", exit_idle_s,
                 "exit when navigation stops for this long (wall s) after it started; 0: never")
      ->check(CLI::Range(0.0, 3600.0));
  convoy::dds::add_dds_options(app, dds);
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::fprintf(stderr, "convoy_agent: %s\n", e.what());
    return 2;
  }

  try {
    convoy::install_shutdown_handlers();
    convoy::mission::MissionOptions run_options;
    if (agents > 0) run_options.agents = agents;
    if (!policy.empty())
      run_options.policy = convoy::behaviours::policy_from_string(policy, "--policy");
    const convoy::mission::MissionConfig m =
        convoy::mission::apply_options(convoy::mission::load_mission(mission_path), run_options);
    for (const std::string& w : convoy::mission::ignored_field_warnings(m)) {
      std::fprintf(stderr, "convoy_agent: %s\n", w.c_str());
    }
    bool known = false;
    for (const auto& v : m.vehicles) known |= v.name == name;
    if (!known) {
      std::fprintf(stderr, "convoy_agent: --name '%s' is not a vehicle of %s\n", name.c_str(),
                   mission_path.c_str());
      return 2;
    }
    std::vector<std::string> roles = convoy::dds::all_roles();
    for (const auto& v : m.vehicles) dds.fleet_vehicles.push_back(v.name);
    dds.default_identity(name);
    const auto qos = convoy::dds::QosLibrary::load(dds, roles);
    const auto network = convoy::dds::NetworkEmulation::from_options(dds, name);
    convoy::dds::Participant fleet(qos, dds.fleet_domain(),
                                   convoy::dds::vehicle_participant_name(name), nullptr,
                                   network.get());
    convoy::dds::Participant bus(qos, dds.bus_domain(), "agent_" + name + "_bus");
    // The emulated network runs delays and caps at the sim's warp, which the bus clock tells.
    std::unique_ptr<convoy::dds::ClockReader> bus_clock;
    if (network) bus_clock = std::make_unique<convoy::dds::ClockReader>(bus);
    const auto second_agent = [&] {
      std::fprintf(stderr,
                   "convoy_agent: another %s is live on fleet domain %d and started first: a "
                   "second fleet on this domain? (give each its own --domain)\n",
                   convoy::dds::vehicle_participant_name(name).c_str(), dds.fleet_domain());
      return 2;
    };
    // Nothing goes out under this name before every live claim to it has been heard.
    if (fleet.await_name_claims()) return second_agent();
    convoy::dds::DdsFleetPort port(fleet, name, convoy::dds::FleetEndpoint::kVehicle);
    convoy::dds::AgentBusLink link(bus, name);
    const convoy::agent::AgentParams agent_params = convoy::mission::agent_params_for(m, name);
    convoy::agent::Agent agent(agent_params, port);
    const double stale_s = agent_params.frontseat.stale_timeout_s;

    const auto wall_start = std::chrono::steady_clock::now();
    // The loop's state, shared by the DDS thread that receives navigation (one tick per
    // sample, in on_nav) and this thread (silence, holding, exit), under `mutex`.
    std::mutex mutex;
    std::condition_variable woken;
    std::optional<int> result;  // set when the run is over, with run()'s answer
    double last_stamp_s = -1.0;
    double first_stamp_s = -1.0;
    std::uint64_t ticks = 0;
    convoy::agent::Role last_role = convoy::agent::Role::kIdle;
    bool last_halted = false;
    auto last_nav_wall = std::chrono::steady_clock::now();
    auto first_nav_wall = last_nav_wall;
    double sim_rate = 1.0;  // sim s per wall s, measured from the navigation stream
    bool holding = false;   // navigation silent: the frontseat's zero thrust goes out
    std::uint64_t holds = 0;

    const auto tick = [&](const convoy::NavState& nav,
                          std::chrono::steady_clock::time_point wall_now) {
      if (holding && nav.stamp_s < last_stamp_s - 0.5 * m.control_period_s) {
        std::fprintf(stderr,
                     "convoy_agent %s: the sim clock came back at %.1f s, before %.1f s where "
                     "it stopped (a new sim run): starting afresh\n",
                     name.c_str(), nav.stamp_s, last_stamp_s);
        result = kStartAfresh;
        woken.notify_all();
        return;
      }
      if (nav.stamp_s <= last_stamp_s) return;  // not newer: silence is judged by the loop
      const double silent_wall_s = std::chrono::duration<double>(wall_now - last_nav_wall).count();
      if (holding) {
        std::fprintf(stderr, "convoy_agent %s: t = %.1f s, navigation back after %.1f s wall\n",
                     name.c_str(), nav.stamp_s, silent_wall_s);
        holding = false;
      } else if (ticks > 0 && silent_wall_s > 0.0) {
        // Sim seconds per wall second, smoothed over about ten ticks.
        const double rate = std::clamp((nav.stamp_s - last_stamp_s) / silent_wall_s, 0.05, 1e3);
        sim_rate = ticks == 1 ? rate : 0.9 * sim_rate + 0.1 * rate;
      }
      last_nav_wall = wall_now;
      last_stamp_s = nav.stamp_s;
      if (network) {
        bus_clock->now_s(0.0);
        network->set_clock(nav.stamp_s, bus_clock->warp());
      }
      if (first_stamp_s < 0.0) {
        first_stamp_s = nav.stamp_s;
        first_nav_wall = wall_now;
      }
      const convoy::frontseat::ThrusterPair cmd = agent.tick(nav.stamp_s, nav);
      link.send(cmd, nav.stamp_s);
      ++ticks;
      const auto& snap = agent.snapshot();
      if (verbose && snap.role != last_role) {
        std::fprintf(stderr, "convoy_agent %s: t = %.1f s, %s%s%s\n", name.c_str(), nav.stamp_s,
                     convoy::agent::to_string(snap.role), snap.target.empty() ? "" : " of ",
                     snap.target.c_str());
      }
      if (verbose && snap.halted != last_halted) {
        std::fprintf(stderr, "convoy_agent %s: t = %.1f s, %s\n", name.c_str(), nav.stamp_s,
                     snap.halted ? "halted" : "resumed");
      }
      last_role = snap.role;
      last_halted = snap.halted;
    };
    link.listen([&](const convoy::NavState& nav) {
      const auto wall_now = std::chrono::steady_clock::now();
      std::lock_guard<std::mutex> lock(mutex);
      if (result) return;
      try {
        tick(nav, wall_now);
      } catch (const std::exception& e) {  // not into the DDS thread: the run ends here
        std::fprintf(stderr, "convoy_agent: %s\n", e.what());
        result = 1;
        woken.notify_all();
      }
    });

    {
      std::unique_lock<std::mutex> lock(mutex);
      while (!result && !convoy::shutdown_requested()) {
        woken.wait_for(lock, std::chrono::milliseconds(kLoopWakeMs));
        if (result) break;
        if (fleet.name_conflict()) {
          result = second_agent();
          break;
        }
        const auto wall_now = std::chrono::steady_clock::now();
        const double silent_wall_s =
            std::chrono::duration<double>(wall_now - last_nav_wall).count();
        if (exit_idle_s > 0.0 && ticks > 0 && silent_wall_s > exit_idle_s) {
          break;  // the sim server has stopped
        }
        if (!dds.secure_keystore.empty() && agent.snapshot().role == convoy::agent::Role::kIdle &&
            port.counters().received == 0) {
          // Idle and deaf: nothing of the autonomy is lost by starting afresh.
          const auto since = ticks == 0 ? wall_start : first_nav_wall;
          if (std::chrono::duration<double>(wall_now - since).count() > kHandshakeWatchdogWallS) {
            std::fprintf(stderr,
                         "convoy_agent %s: secured, and after %.0f s (wall) it has heard %s: a "
                         "DDS-Security handshake that failed is never retried by Fast DDS 2.9, "
                         "starting afresh\n",
                         name.c_str(), kHandshakeWatchdogWallS,
                         ticks == 0 ? "no navigation from the sim server"
                                    : "no other vehicle while the clock runs");
            result = kStartAfresh;
            break;
          }
        }
        // Silent longer than the frontseat's stale timeout (sim s, at the measured rate), and
        // longer than a busy machine's scheduling hiccup: the frontseat's zero thrust goes
        // out, stamped as the last input.
        const double silent_sim_s = silent_wall_s * sim_rate;
        if (ticks > 0 && silent_sim_s > stale_s && silent_wall_s > kHiccupWallS) {
          link.send(agent.hold(last_stamp_s + silent_sim_s), last_stamp_s);
          if (!holding) {
            std::fprintf(stderr,
                         "convoy_agent %s: t = %.1f s, navigation silent for %.1f sim s: "
                         "holding, zero thrust\n",
                         name.c_str(), last_stamp_s, silent_sim_s);
            ++holds;
          }
          holding = true;
        }
      }
      if (!result) result = 0;
    }
    link.stop_listening();  // the state above is this thread's alone from here
    const double wall_s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
    const auto c = port.counters();
    std::fprintf(
        stderr,
        "convoy_agent %s: stats sim_s=%.1f wall_s=%.2f cpu_s=%.3f ticks=%llu "
        "published=%llu published_bytes=%llu received=%llu rejected=%llu "
        "rejected_nav=%llu unknown_kind=%llu forged=%llu write_failures=%llu points_queued=%llu "
        "points_missing=%llu holds=%llu%s%s\n",
        name.c_str(), first_stamp_s < 0.0 ? 0.0 : last_stamp_s - first_stamp_s, wall_s,
        convoy::process_cpu_seconds(), static_cast<unsigned long long>(ticks),
        static_cast<unsigned long long>(c.published),
        static_cast<unsigned long long>(c.published_bytes),
        static_cast<unsigned long long>(c.received),
        static_cast<unsigned long long>(agent.rejected().total()),
        static_cast<unsigned long long>(link.rejected()),
        static_cast<unsigned long long>(c.unknown_kind), static_cast<unsigned long long>(c.forged),
        static_cast<unsigned long long>(c.write_failures + link.write_failures()),
        static_cast<unsigned long long>(agent.snapshot().points_queued),
        static_cast<unsigned long long>(agent.snapshot().points_missing),
        static_cast<unsigned long long>(holds), network ? " " : "",
        network ? network->stats().c_str() : "");
    return *result;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "convoy_agent: %s\n", e.what());
    return 1;
  }
}

}  // namespace

int main(int argc, char** argv) {
  const int code = run(argc, argv);
  if (code != kStartAfresh) return code;
  ::execv("/proc/self/exe", argv);
  std::fprintf(stderr, "convoy_agent: cannot start afresh (exec /proc/self/exe): %s\n",
               std::strerror(errno));
  return 1;
}
