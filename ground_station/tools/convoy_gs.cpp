// convoy_gs: the ground station. Posts waypoint and convoy tasks, shows the live convoy status,
// logs every fleet topic to a protobuf length-delimited file, reports a log's metrics (the same
// table and JSON as convoy_bench), halts and resumes the fleet, and offers all of it at an
// interactive prompt (console).

#include <editline/readline.h>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <deque>
#include <exception>
#include <filesystem>
#include <functional>
#include <future>
#include <iostream>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <set>
#include <string>
#include <thread>
#include <vector>

#include <fmt/core.h>
#include <nlohmann/json.hpp>

#include "convoy/common/data_files.h"
#include "convoy/common/process_cpu.h"
#include "convoy/common/shutdown.h"
#include "convoy/gs/command_tracker.h"
#include "convoy/gs/fleet_log.h"
#include "convoy/gs/ground_station.h"
#include "convoy/gs/log_report.h"
#include "convoy/gs/map_frame.h"
#include "convoy/gs/map_server.h"
#include "convoy/gs/status_board.h"
#include "convoy/metrics/run_report.h"
#include "convoy/mission/mission_loader.h"
#include "convoy/mission/mission_options.h"

namespace {

using convoy::gs::GroundStation;

struct Settings {
  convoy::dds::DdsOptions dds;
  std::string mission_path = convoy::find_data_file("missions/stress_circuit.pbtxt");
  int agents = 0;
  std::string policy;
};

struct TaskArgs {
  double at_s = -1.0;
  int wait_vehicles = -1;  ///< -1: every vehicle of the mission; 0: do not wait
  double wait_timeout_s = 60.0;
  std::string points;
  double speed_mps = -1.0;
  int laps = 0;
  std::string target;
};
struct StatusArgs {
  bool once = false;
  bool until_complete = false;
  double period_s = 1.0;
};
struct LogArgs {
  std::string out;
  bool until_complete = false;
  double duration_s = -1.0;
  double grace_s = 3.0;
  bool append = false;
};
struct CommandArgs {
  std::string vehicle;  ///< empty: every vehicle
  double ack_timeout_s = 5.0;
};
struct ServeArgs {
  convoy::gs::MapServerOptions server;
  std::string log;            ///< replay this fleet log instead of the live fleet
  double frame_step_s = 0.5;  ///< sim seconds between frames
  double stale_s = 5.0;       ///< sim seconds unheard before a vehicle shows silent
  CommandArgs command;
};
struct ReportArgs {
  std::string file;
  bool json = false;
  std::string out;
};

convoy::mission::MissionConfig mission_of(const Settings& s);

// The DDS node is made on first use, so that `report` and `--help` need no network.
class Station {
 public:
  explicit Station(const Settings& s) : settings_(s) {}
  /// `writes`: the command sends tasks or ground commands; a node made for listening only is
  /// made again when a later console command writes.
  GroundStation& get(bool writes = true) {
    if (gs_ && writes && !writes_) gs_.reset();
    if (!gs_) {
      // The fleet's names, for static discovery (a command that needs no mission still runs
      // without them: the participant says so if its profile needs them).
      convoy::dds::DdsOptions dds = settings_.dds;
      try {
        for (const auto& v : mission_of(settings_).vehicles) dds.fleet_vehicles.push_back(v.name);
      } catch (const convoy::ConfigError&) {
      }
      dds.default_identity("ground_station");
      gs_ = std::make_unique<GroundStation>(dds, writes);
      writes_ = writes;
    }
    return *gs_;
  }

 private:
  Settings settings_;
  std::unique_ptr<GroundStation> gs_;
  bool writes_ = false;
};

convoy::mission::MissionConfig mission_of(const Settings& s) {
  convoy::mission::MissionOptions o;
  if (s.agents > 0) o.agents = s.agents;
  if (!s.policy.empty()) o.policy = convoy::behaviours::policy_from_string(s.policy, "--policy");
  return convoy::mission::apply_options(convoy::mission::load_mission(s.mission_path), o);
}

// Waits (wall time, up to timeout_s) until `count` vehicles report a status in which each hears
// the node reports of all the others, and this node has discovered each one's task reader: an
// auction posted earlier would close before a vehicle still being discovered could bid (or
// even hear the task). Returns false on timeout or shutdown, after one line on stderr naming
// who was ready.
bool wait_for_fleet(GroundStation& gs, int count, double timeout_s) {
  std::map<std::string, int> heard;  // vehicle -> peers it hears, from its latest status
  const auto until = std::chrono::steady_clock::now() +
                     std::chrono::milliseconds(static_cast<long>(timeout_s * 1000.0));
  std::set<std::string> reading;
  auto ready = [&] {
    int n = 0;
    for (const auto& [name, peers] : heard) {
      n += peers >= count - 1 && reading.count(name) != 0 ? 1 : 0;
    }
    return n;
  };
  while (!convoy::shutdown_requested() && std::chrono::steady_clock::now() < until) {
    for (const auto& msg : gs.poll(0.05)) {
      if (const auto* st = std::get_if<convoy::fleet::ConvoyStatus>(&msg)) {
        heard[st->vehicle] = st->peers_heard;
      }
    }
    reading = gs.vehicles_reading_tasks();
    if (ready() >= count) return true;
  }
  std::string who;
  for (const auto& [name, peers] : heard) {
    who += (who.empty() ? "" : ", ") + name + " hears " + std::to_string(peers) +
           (reading.count(name) != 0 ? "" : " (its task reader not discovered)");
  }
  std::fprintf(stderr,
               "convoy_gs: task: %d of %d vehicles ready after %.0f s (%s); posting anyway\n",
               ready(), count, timeout_s, who.empty() ? "none reporting" : who.c_str());
  return false;
}

// Posts a task and re-posts it every rebid period until its bid window closes (the auction's
// issuer duty), then waits for the winner to report its new role.
int post_task(Station& station, const Settings& s, convoy::fleet::Task task, double at_s) {
  const auto m = mission_of(s);
  GroundStation& gs = station.get();
  task.issuer = "gs";
  task.posted_s = gs.now_s(60.0);
  while (task.posted_s < at_s && !convoy::shutdown_requested()) {
    gs.poll(0.01);
    task.posted_s = gs.now_s();
  }
  const double close_s = task.posted_s + m.auction.bid_window_s;
  double last_post_s = -1e9;
  convoy::gs::StatusBoard board;
  std::string winner;
  const double give_up_s = close_s + 30.0;
  for (double now = task.posted_s; !convoy::shutdown_requested(); now = gs.now_s()) {
    if (now < close_s && now - last_post_s >= m.auction.rebid_period_s) {
      gs.publish(task);
      last_post_s = now;
    }
    for (const auto& msg : gs.poll(0.05)) {
      if (const auto* st = std::get_if<convoy::fleet::ConvoyStatus>(&msg)) {
        const bool won =
            task.kind == convoy::fleet::TaskKind::kWaypoint
                ? st->role == convoy::fleet::Role::kLeader
                : st->role == convoy::fleet::Role::kFollower && st->target == task.target;
        if (won && winner.empty()) winner = st->vehicle;
      }
    }
    if (!winner.empty() && now >= close_s) break;
    if (now > give_up_s) break;
  }
  gs.flush(2.0);
  if (winner.empty()) {
    std::printf("task %u posted at t = %.1f s; no vehicle took it\n", task.task_id, task.posted_s);
    return 1;
  }
  std::printf("task %u posted at t = %.1f s; won by %s\n", task.task_id, task.posted_s,
              winner.c_str());
  return 0;
}

int task_waypoint(Station& station, const Settings& s, const TaskArgs& a) {
  const auto m = mission_of(s);
  const int wait = a.wait_vehicles >= 0 ? a.wait_vehicles : static_cast<int>(m.vehicles.size());
  if (wait > 0) wait_for_fleet(station.get(), wait, a.wait_timeout_s);
  convoy::fleet::Task t;
  t.task_id = 1;
  t.kind = convoy::fleet::TaskKind::kWaypoint;
  t.points = a.points.empty() ? m.waypoint.points
                              : convoy::mission::parse_point_string(a.points, "--points");
  t.speed_mps = a.speed_mps > 0.0 ? a.speed_mps : m.waypoint.speed_mps;
  t.laps = a.laps > 0 ? a.laps : m.waypoint.laps;
  return post_task(station, s, t, a.at_s);
}

// A convoy task behind `target` (default: the tail of the longest chain heard), for vehicles
// not yet in the convoy. Ids in the ground station's own range keep clear of the agents'.
int task_convoy(Station& station, const Settings& s, const TaskArgs& a) {
  GroundStation& gs = station.get();
  std::vector<std::string> chain;
  std::map<std::string, convoy::fleet::NodeReport> reports;
  std::uint32_t max_id = 0;
  const auto until = std::chrono::steady_clock::now() + std::chrono::milliseconds(1500);
  while (std::chrono::steady_clock::now() < until) {
    for (const auto& msg : gs.poll(0.05)) {
      if (const auto* t = std::get_if<convoy::fleet::Task>(&msg)) {
        if (t->chain.size() > chain.size()) chain = t->chain;
        max_id = std::max(max_id, t->task_id);
      } else if (const auto* n = std::get_if<convoy::fleet::NodeReport>(&msg)) {
        reports[n->vehicle] = *n;
      }
    }
  }
  convoy::fleet::Task t;
  t.kind = convoy::fleet::TaskKind::kConvoy;
  t.task_id = std::max<std::uint32_t>(max_id + 1, 1u << 30);
  t.target = a.target.empty() ? (chain.empty() ? std::string() : chain.back()) : a.target;
  if (t.target.empty()) {
    std::fprintf(stderr, "convoy_gs: task convoy: no convoy heard yet; give --target NAME\n");
    return 2;
  }
  const auto it = reports.find(t.target);
  if (it == reports.end()) {
    std::fprintf(stderr, "convoy_gs: task convoy: --target '%s' is not reporting\n",
                 t.target.c_str());
    return 2;
  }
  t.target_x_m = it->second.x_m;
  t.target_y_m = it->second.y_m;
  const auto pos = std::find(chain.begin(), chain.end(), t.target);
  t.chain.assign(chain.begin(), pos == chain.end() ? chain.end() : pos + 1);
  if (pos == chain.end()) t.chain.push_back(t.target);
  return post_task(station, s, t, a.at_s);
}

int status(Station& station, const StatusArgs& a) {
  GroundStation& gs = station.get(false);
  convoy::gs::StatusBoard board;
  const bool tty = ::isatty(STDOUT_FILENO) != 0;
  auto next = std::chrono::steady_clock::now() +
              std::chrono::milliseconds(a.once ? 1500 : static_cast<int>(a.period_s * 1000));
  while (!convoy::shutdown_requested()) {
    for (const auto& msg : gs.poll(0.05)) board.update(msg);
    if (std::chrono::steady_clock::now() < next) continue;
    next += std::chrono::milliseconds(static_cast<int>(a.period_s * 1000));
    const std::string table = board.render(gs.now_s());
    if (tty && !a.once) std::printf("\033[H\033[2J");
    std::printf("%s", table.c_str());
    if (!a.once && !tty) std::printf("\n");
    std::fflush(stdout);
    if (a.once || (a.until_complete && board.route_complete())) break;
  }
  return 0;
}

// One line "SIM_S WARP" per period while the sim clock runs: the kernel network back-end
// schedules the scenario's phases on it.
// Lists the participants heard on the fleet domain within wait_s, one name per line (agents
// as agent_NAME, the sim server's fleet side as sim_server_clock), so that a script can see
// whether a domain is taken before starting a fleet on it.
int peers(Station& station, double wait_s) {
  GroundStation& gs = station.get(false);
  std::this_thread::sleep_for(std::chrono::duration<double>(wait_s));
  for (const std::string& name : gs.peers()) std::printf("%s\n", name.c_str());
  return 0;
}

int clock(Station& station, const StatusArgs& a) {
  GroundStation& gs = station.get(false);
  double last = -1.0;
  while (!convoy::shutdown_requested()) {
    const double now = gs.now_s(60.0);
    if (now != last) {
      std::printf("%.3f %.3f\n", now, gs.warp());
      std::fflush(stdout);
      last = now;
    }
    std::this_thread::sleep_for(std::chrono::duration<double>(a.period_s));
  }
  return 0;
}

int log_fleet(Station& station, const Settings& s, const LogArgs& a) {
  const auto m = mission_of(s);
  GroundStation& gs = station.get(false);
  const double start_s = gs.now_s(60.0);
  convoy::log::LogHeader h;
  h.set_mission(s.mission_path);
  convoy::gs::set_header_policy(h, m.policy);
  h.set_ideal_range_m(m.policy == convoy::behaviours::Policy::kBaseline
                          ? m.baseline.ideal_range_m
                          : m.convoy_pd.ideal_range_m);
  h.set_vehicles(static_cast<int>(m.vehicles.size()));
  h.set_seed(m.seed);
  h.set_warp(gs.warp());
  if (!a.out.empty())
    std::filesystem::create_directories(std::filesystem::absolute(a.out).parent_path());
  convoy::gs::LogWriter writer(
      a.out, h, a.append ? convoy::gs::LogMode::kAppend : convoy::gs::LogMode::kCreate);
  if (writer.appended_to() > 0) {
    std::fprintf(stderr, "convoy_gs: appending to %s after its %llu records%s\n", a.out.c_str(),
                 static_cast<unsigned long long>(writer.appended_to()),
                 writer.cut_bytes() > 0 ? (", its torn last record (" +
                                           std::to_string(writer.cut_bytes()) + " bytes) cut off")
                                              .c_str()
                                        : "");
  }
  convoy::gs::StatusBoard board;
  std::optional<double> complete_s;
  while (!convoy::shutdown_requested()) {
    const auto inbox = gs.poll(0.1);
    const double now = gs.now_s();
    for (const auto& msg : inbox) {
      writer.write(msg, now);
      board.update(msg);
    }
    // At most one poll's records are lost when the ground station is killed.
    if (!inbox.empty()) writer.flush();
    if (a.until_complete && !complete_s && board.route_complete()) complete_s = now;
    if (complete_s && now - *complete_s >= a.grace_s) break;
    if (a.duration_s > 0.0 && now - start_s >= a.duration_s) break;
  }
  writer.close();
  std::fprintf(stderr, "convoy_gs: logged %llu records to %s\n",
               static_cast<unsigned long long>(writer.records()), a.out.c_str());
  std::fprintf(
      stderr, "convoy_gs: stats sim_s=%.1f cpu_s=%.3f records=%llu rejected=%llu forged=%llu%s%s\n",
      gs.now_s() - start_s, convoy::process_cpu_seconds(),
      static_cast<unsigned long long>(writer.records()),
      static_cast<unsigned long long>(gs.rejected().total()),
      static_cast<unsigned long long>(gs.port_counters().forged), gs.network() ? " " : "",
      gs.network() ? gs.network()->stats().c_str() : "");
  return 0;
}

int report(const ReportArgs& a) {
  const convoy::gs::FleetLog log = convoy::gs::read_log(a.file);
  const convoy::metrics::RunResult r = convoy::gs::report_from_log(log);
  if (a.json) {
    std::cout << nlohmann::json{{"runs", nlohmann::json::array({convoy::metrics::run_to_json(r)})},
                                {"log", {{"records", log.records}, {"truncated", log.truncated}}}}
                     .dump()
              << "\n";
  } else {
    convoy::metrics::print_run_table(r);
    if (log.truncated) std::printf("(the log's last record was cut short and is skipped)\n");
  }
  if (!a.out.empty()) {
    std::filesystem::create_directories(a.out);
    convoy::metrics::write_run_csv(a.out, r);
    if (!convoy::metrics::plot_runs(a.out, "convoy_gs")) return 1;
  }
  return r.convoy_formed ? 0 : 3;
}

// One line per record, for reading a log by eye or with grep.
int dump(const ReportArgs& a) {
  const convoy::gs::FleetLog log = convoy::gs::read_log(a.file);
  std::printf("header %s\n", log.header.ShortDebugString().c_str());
  for (const auto& m : log.messages) {
    std::printf("%.2f %s\n", m.received_sim_s,
                convoy::gs::to_record(m.message, m.received_sim_s).ShortDebugString().c_str());
  }
  return 0;
}

// Sends a halt, resume or return to one vehicle or all, re-sending it (same id) until every
// vehicle it is for acknowledges it in its status or a.ack_timeout_s of wall time pass. "All"
// means the mission's vehicles and any other vehicle heard. Prints who acknowledged and who
// did not; exit 1 if anyone did not, 2 for a vehicle that is neither in the mission nor heard.
// Every fleet sample heard meanwhile is also handed to `observe` (the map server's board).
struct CommandOutcome {
  int code = 0;      ///< the exit code of `convoy_gs halt` and the like
  std::string text;  ///< what it says (one or two lines)
};
CommandOutcome send_ground_command(
    Station& station, const Settings& s, convoy::fleet::GroundCommandKind kind,
    const CommandArgs& a,
    const std::function<void(const convoy::fleet::FleetMessage&)>& observe = {}) {
  using Clock = std::chrono::steady_clock;
  const char* name = convoy::fleet::to_string(kind);
  const auto m = mission_of(s);
  GroundStation& gs = station.get();
  std::set<std::string> mission_vehicles;
  for (const auto& v : m.vehicles) mission_vehicles.insert(v.name);

  // Listen until the vehicles it is for are heard and their command readers discovered (a
  // volatile command sent earlier would not reach them), at most a few seconds.
  convoy::gs::StatusBoard board;
  const auto poll = [&] {
    auto inbox = gs.poll(0.05);
    if (observe) {
      for (const auto& msg : inbox) observe(msg);
    }
    return inbox;
  };
  const auto heard_all = [&](const std::set<std::string>& want) {
    const auto reading = gs.vehicles_reading_commands();
    const auto names = board.names();
    for (const std::string& v : want) {
      if (reading.count(v) == 0 || std::find(names.begin(), names.end(), v) == names.end()) {
        return false;
      }
    }
    return true;
  };
  std::set<std::string> expected;
  if (!a.vehicle.empty()) {
    expected.insert(a.vehicle);
  } else {
    expected = mission_vehicles;
  }
  const auto listen_until = Clock::now() + std::chrono::milliseconds(3000);
  do {
    for (const auto& msg : poll()) board.update(msg);
  } while (!convoy::shutdown_requested() && Clock::now() < listen_until && !heard_all(expected));
  // The vehicles discover this node's writer about when it discovers their readers; a sample
  // sent before they have would wait for the writer's next heartbeat. A moment more, then.
  const auto settle_until = Clock::now() + std::chrono::milliseconds(300);
  while (!convoy::shutdown_requested() && Clock::now() < settle_until) {
    for (const auto& msg : poll()) board.update(msg);
  }
  const auto names = board.names();
  if (a.vehicle.empty()) {
    expected.insert(names.begin(), names.end());
  } else if (mission_vehicles.count(a.vehicle) == 0 &&
             std::find(names.begin(), names.end(), a.vehicle) == names.end()) {
    std::string heard;
    for (const auto& n : names) heard += (heard.empty() ? "" : ", ") + n;
    return {2, fmt::format("convoy_gs: {}: --vehicle '{}' is not a vehicle of {} and is not "
                           "heard on fleet domain {} (heard: {})",
                           name, a.vehicle, s.mission_path, gs.fleet_domain(),
                           heard.empty() ? "none" : heard)};
  }

  convoy::fleet::GroundCommand c;
  c.kind = kind;
  c.stamp_s = gs.now_s();
  c.command_id = convoy::gs::new_command_id();
  c.vehicle = a.vehicle;
  convoy::gs::CommandTracker tracker(c, expected);
  const auto start = Clock::now();
  const auto seconds = [&start] {
    return std::chrono::duration<double>(Clock::now() - start).count();
  };
  while (!convoy::shutdown_requested() && !tracker.complete() && seconds() < a.ack_timeout_s) {
    if (tracker.send_due(seconds())) gs.publish(tracker.command());
    for (const auto& msg : poll()) tracker.update(msg);
  }
  const auto join = [](const auto& list) {
    std::string out;
    for (const auto& v : list) out += (out.empty() ? "" : ", ") + v;
    return out;
  };
  const std::string target = a.vehicle.empty() ? "every vehicle" : a.vehicle;
  CommandOutcome out{0, fmt::format("{} (id {}) to {} at t = {:.1f} s: acknowledged by {} in "
                                    "{:.2f} s ({} sends)",
                                    name, c.command_id, target, c.stamp_s,
                                    tracker.acknowledged().empty() ? std::string("none")
                                                                   : join(tracker.acknowledged()),
                                    seconds(), tracker.sends())};
  if (!tracker.complete()) {
    out.code = 1;
    out.text += fmt::format("\n{} NOT acknowledged by {} within {:.1f} s", name,
                            join(tracker.missing()), a.ack_timeout_s);
  }
  return out;
}

int ground_command(Station& station, const Settings& s, convoy::fleet::GroundCommandKind kind,
                   const CommandArgs& a) {
  const CommandOutcome out = send_ground_command(station, s, kind, a);
  std::fprintf(out.code == 2 ? stderr : stdout, "%s\n", out.text.c_str());
  std::fflush(stdout);
  return out.code;
}

// The browser map (map_server.h): live from the fleet domain, or a fleet log replayed.
int serve(Station& station, const Settings& s, const ServeArgs& a) {
  using convoy::gs::MapFrame;
  const auto m = mission_of(s);
  nlohmann::json route = nlohmann::json::array();
  for (const auto& p : m.waypoint.points) route.push_back({p.x_m, p.y_m});
  nlohmann::json region = nlohmann::json::array();
  for (const auto& p : m.op_region.polygon) region.push_back({p.x_m, p.y_m});
  nlohmann::json vehicles = nlohmann::json::array();
  for (const auto& v : m.vehicles) vehicles.push_back(v.name);
  const double in_range_m =
      convoy::mission::agent_params_for(m, m.vehicles.front().name).in_range_tolerance_m;
  const bool live = a.log.empty();
  nlohmann::json info{{"mode", live ? "live" : "replay"},
                      {"route", route},
                      {"region", region},
                      {"vehicles", vehicles},
                      {"in_range_m", in_range_m},
                      {"stale_s", a.stale_s},
                      {"mission", s.mission_path}};

  // Commands from the page run on this thread, the one that owns the DDS node.
  struct Pending {
    convoy::fleet::GroundCommandKind kind;
    std::string vehicle;
    std::promise<convoy::gs::CommandReply> reply;
  };
  std::mutex pending_mutex;
  std::deque<std::shared_ptr<Pending>> pending;
  const double reply_wait_s = a.command.ack_timeout_s + 10.0;
  const auto hook = [&](convoy::fleet::GroundCommandKind kind, const std::string& vehicle) {
    auto p = std::make_shared<Pending>();
    p->kind = kind;
    p->vehicle = vehicle;
    auto done = p->reply.get_future();
    {
      std::lock_guard<std::mutex> lock(pending_mutex);
      pending.push_back(p);
    }
    if (done.wait_for(std::chrono::duration<double>(reply_wait_s)) != std::future_status::ready) {
      return convoy::gs::CommandReply{504, {{"error", "the ground station did not answer"}}};
    }
    return done.get();
  };

  std::optional<convoy::gs::FleetLog> log;
  if (!live) {
    log = convoy::gs::read_log(a.log);
    for (const auto& msg : log->messages) {
      if (auto r = convoy::gs::route_of(msg.message)) {
        route = nlohmann::json::array();
        for (const auto& p : *r) route.push_back({p.x_m, p.y_m});
      }
    }
    info["route"] = route;
    info["log"] = a.log;
  }
  convoy::gs::MapServer server(a.server, info, hook);
  if (log) server.set_frames(convoy::gs::replay_frames(*log, a.frame_step_s, a.stale_s));
  GroundStation* gs = live ? &station.get(a.server.allow_commands) : nullptr;
  if (gs != nullptr) server.set_info("fleet_domain", gs->fleet_domain());
  server.start();
  std::printf("convoy_gs serve: http://%s:%d/ (%s%s)\n", a.server.bind.c_str(), server.port(),
              live ? "live" : "replay of ", live ? "" : a.log.c_str());
  std::fflush(stdout);

  convoy::gs::StatusBoard board;
  convoy::gs::PticCounter ptic;
  std::optional<double> next_frame_s;
  std::uint64_t frames = 0;
  const auto started = std::chrono::steady_clock::now();
  while (!convoy::shutdown_requested()) {
    if (gs == nullptr) {
      std::this_thread::sleep_for(std::chrono::milliseconds(100));
      continue;
    }
    for (const auto& msg : gs->poll(0.05)) {
      board.update(msg);
      if (auto r = convoy::gs::route_of(msg)) {
        nlohmann::json points = nlohmann::json::array();
        for (const auto& p : *r) points.push_back({p.x_m, p.y_m});
        server.set_info("route", points);
      }
    }
    std::optional<double> now;
    try {
      now = gs->now_s(0.0);
    } catch (const std::runtime_error&) {  // no sim clock yet: no frame yet
    }
    if (now && (!next_frame_s || *now >= *next_frame_s || *now < *next_frame_s - 60.0)) {
      MapFrame f = convoy::gs::make_frame(board, *now, a.stale_s);
      ptic.count(f);
      server.push(f);
      ++frames;
      next_frame_s = *now + a.frame_step_s;
    }
    std::shared_ptr<Pending> job;
    {
      std::lock_guard<std::mutex> lock(pending_mutex);
      if (!pending.empty()) {
        job = pending.front();
        pending.pop_front();
      }
    }
    if (job) {
      CommandArgs args = a.command;
      args.vehicle = job->vehicle;
      const CommandOutcome out =
          send_ground_command(station, s, job->kind, args,
                              [&](const convoy::fleet::FleetMessage& msg) { board.update(msg); });
      std::printf("convoy_gs serve: %s\n", out.text.c_str());
      std::fflush(stdout);
      job->reply.set_value({out.code == 0   ? 200
                            : out.code == 2 ? 404
                                            : 504,
                            {{"ok", out.code == 0}, {"text", out.text}}});
    }
  }
  {
    std::lock_guard<std::mutex> lock(pending_mutex);
    for (auto& p : pending)
      p->reply.set_value({503, {{"error", "the ground station is stopping"}}});
    pending.clear();
  }
  server.stop();
  std::fprintf(stderr, "convoy_gs serve: stats wall_s=%.1f cpu_s=%.3f frames=%llu\n",
               std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count(),
               convoy::process_cpu_seconds(), static_cast<unsigned long long>(frames));
  return 0;
}

int console(Station& station, Settings& s);

// Builds the command line and runs one command. `interactive`: inside the console.
int run(int argc, const char* const* argv, Station* station_in, Settings& s, bool interactive) {
  CLI::App app{"Ground station of the DDS convoy"};
  app.require_subcommand(1);
  if (!interactive) {
    convoy::dds::add_dds_options(app, s.dds);
    app.add_option("--mission", s.mission_path, "mission file (defaults of tasks, log header)")
        ->capture_default_str();
    app.add_option("--agents", s.agents, "total vehicles, as given to sim_server and the agents")
        ->check(CLI::Range(2, 200));
    app.add_option("--policy", s.policy, "the agents' policy, for the log header")
        ->check(CLI::IsMember({"baseline", "pd", "pd_psc"}));
  }
  TaskArgs ta;
  StatusArgs sa;
  LogArgs la;
  ReportArgs ra;
  auto* task = app.add_subcommand("task", "post a task to the fleet: waypoint or convoy");
  auto* wp = task->add_subcommand("waypoint", "the route to drive: its auction picks the leader");
  wp->add_option("--points", ta.points, "route \"x,y:x,y:...\" (default: the mission's circuit)");
  wp->add_option("--speed", ta.speed_mps, "leader speed, m/s")->check(CLI::Range(0.1, 2.0));
  wp->add_option("--laps", ta.laps, "laps of the route")->check(CLI::Range(1, 100));
  wp->add_option("--at-s", ta.at_s, "post at this sim time (waits for it; default: now)");
  wp->add_option("--wait-vehicles", ta.wait_vehicles,
                 "first wait until this many vehicles hear each other (default: the mission's "
                 "vehicles; 0: no wait)")
      ->check(CLI::Range(0, 1000));
  wp->add_option("--wait-timeout-s", ta.wait_timeout_s,
                 "give up waiting after this many wall seconds and post anyway")
      ->capture_default_str()
      ->check(CLI::Range(0.1, 3600.0));
  auto* cv = task->add_subcommand("convoy", "open the convoy to free vehicles behind a vehicle");
  cv->add_option("--target", ta.target, "vehicle to follow (default: the convoy's tail)");
  auto* st = app.add_subcommand("status", "live table of every vehicle's convoy state");
  st->add_flag("--once", sa.once, "print one snapshot and exit");
  st->add_flag("--until-complete", sa.until_complete, "exit when the leader's route is complete");
  st->add_option("--period-s", sa.period_s, "refresh period, wall seconds")
      ->check(CLI::Range(0.1, 60.0));
  StatusArgs ka;
  ka.period_s = 0.2;
  auto* ck = app.add_subcommand("clock", "print \"SIM_S WARP\" as the sim clock runs");
  ck->add_option("--period-s", ka.period_s, "wall seconds between lines")
      ->capture_default_str()
      ->check(CLI::Range(0.01, 60.0));
  double peers_wait_s = 1.5;
  auto* pe = app.add_subcommand("peers", "list the participants heard on the fleet domain");
  pe->add_option("--wait-s", peers_wait_s, "wall seconds to listen first")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 60.0));
  auto* lg = app.add_subcommand("log", "record every fleet topic to a protobuf log");
  lg->add_option("--out", la.out, "log file")->required();
  lg->add_flag("--append", la.append,
               "go on with the log in --out if there is one (a restarted ground station)");
  lg->add_flag("--until-complete", la.until_complete,
               "stop a few sim seconds after the leader's route is complete");
  lg->add_option("--duration-s", la.duration_s, "stop after this much sim time")
      ->check(CLI::Range(1.0, 1e6));
  auto* rp = app.add_subcommand("report", "metrics of a fleet log (convoy_bench's table/JSON)");
  rp->add_option("file", ra.file, "fleet log")->required();
  rp->add_flag("--json", ra.json, "one JSON object, as convoy_bench --json");
  rp->add_option("--out", ra.out, "directory for CSV time series and plots");
  auto* dp = app.add_subcommand("dump", "print a fleet log, one record per line");
  dp->add_option("file", ra.file, "fleet log")->required();
  CommandArgs ca;
  auto* halt = app.add_subcommand("halt", "all-stop every vehicle (or one), keeping the convoy");
  auto* resume = app.add_subcommand("resume", "let every halted vehicle (or one) go on");
  auto* ret = app.add_subcommand(
      "return", "every vehicle (or one) leaves the convoy, drives to its home point and holds");
  for (CLI::App* c : {halt, resume, ret}) {
    c->add_option("--vehicle", ca.vehicle, "only this vehicle (default: every vehicle)");
    c->add_option("--ack-timeout-s", ca.ack_timeout_s,
                  "wall seconds to wait for every vehicle's acknowledgement")
        ->capture_default_str()
        ->check(CLI::Range(0.1, 600.0));
  }
  ServeArgs va;
  auto* sv = app.add_subcommand("serve", "the live map (or a log's replay) in the browser");
  sv->add_option("--port", va.server.port, "TCP port (0: any free one)")
      ->capture_default_str()
      ->check(CLI::Range(0, 65535));
  sv->add_option("--bind", va.server.bind, "address to listen on")->capture_default_str();
  sv->add_option("--log", va.log, "replay this fleet log instead of the live fleet")
      ->check(CLI::ExistingFile);
  sv->add_flag("--allow-commands", va.server.allow_commands,
               "show halt / resume on the page (the same commands as convoy_gs halt / resume)");
  sv->add_option("--push-hz", va.server.push_hz, "live frames pushed to a page per wall second")
      ->capture_default_str()
      ->check(CLI::Range(0.1, 100.0));
  sv->add_option("--frame-step-s", va.frame_step_s, "sim seconds between frames")
      ->capture_default_str()
      ->check(CLI::Range(0.1, 60.0));
  sv->add_option("--stale-s", va.stale_s, "sim seconds unheard before a vehicle shows silent")
      ->capture_default_str()
      ->check(CLI::Range(0.5, 3600.0));
  sv->add_option("--ack-timeout-s", va.command.ack_timeout_s,
                 "wall seconds a command from the page waits for every acknowledgement")
      ->capture_default_str()
      ->check(CLI::Range(0.1, 600.0));
  CLI::App* con = nullptr;
  if (!interactive) con = app.add_subcommand("console", "interactive prompt for these commands");
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::fprintf(stderr, "convoy_gs: %s\n", e.what());
    return 2;
  }
  std::unique_ptr<Station> own;
  if (station_in == nullptr) own = std::make_unique<Station>(s);
  Station& station = station_in != nullptr ? *station_in : *own;
  if (*task && !*wp && !*cv) {
    std::fprintf(stderr, "convoy_gs: task: expected 'waypoint' or 'convoy'%s%s\n",
                 task->remaining().empty() ? "" : ", not ",
                 task->remaining().empty() ? "" : task->remaining().front().c_str());
    return 2;
  }
  if (*wp) return task_waypoint(station, s, ta);
  if (*cv) return task_convoy(station, s, ta);
  if (*st) return status(station, sa);
  if (*lg) return log_fleet(station, s, la);
  if (*ck) return clock(station, ka);
  if (*pe) return peers(station, peers_wait_s);
  if (*rp) return report(ra);
  if (*dp) return dump(ra);
  if (*sv) return serve(station, s, va);
  if (*halt) return ground_command(station, s, convoy::fleet::GroundCommandKind::kHalt, ca);
  if (*resume) return ground_command(station, s, convoy::fleet::GroundCommandKind::kResume, ca);
  if (*ret) return ground_command(station, s, convoy::fleet::GroundCommandKind::kReturn, ca);
  if (con != nullptr && *con) return console(station, s);
  return 2;
}

// Splits a console line into words; "..." and '...' keep spaces.
std::vector<std::string> split_words(const std::string& line) {
  std::vector<std::string> words;
  std::string cur;
  char quote = 0;
  bool any = false;
  for (char c : line) {
    if (quote != 0) {
      if (c == quote) {
        quote = 0;
      } else {
        cur += c;
      }
    } else if (c == '"' || c == '\'') {
      quote = c;
      any = true;
    } else if (c == ' ' || c == '\t') {
      if (any || !cur.empty()) words.push_back(cur);
      cur.clear();
      any = false;
    } else {
      cur += c;
    }
  }
  if (any || !cur.empty()) words.push_back(cur);
  return words;
}

int console(Station& station, Settings& s) {
  std::printf(
      "convoy_gs console (fleet domain %d). Commands: task waypoint|convoy, status, log, report,\n"
      "dump, halt, resume, return [--vehicle NAME]; 'help', 'history', 'quit'. Ctrl-C interrupts\n"
      "a running command.\n",
      s.dds.fleet_domain());
  using_history();
  while (true) {
    char* raw = readline("gs> ");
    if (raw == nullptr) break;  // end of input
    const std::string line(raw);
    std::free(raw);
    const auto words = split_words(line);
    if (words.empty()) continue;
    add_history(line.c_str());
    if (words[0] == "quit" || words[0] == "exit") break;
    if (words[0] == "history") {
      for (int i = 1; i <= history_length; ++i) {
        if (HIST_ENTRY* e = history_get(history_base + i - 1)) std::printf("%4d  %s\n", i, e->line);
      }
      continue;
    }
    static const std::set<std::string> kCommands{"task", "status", "log",    "report",
                                                 "dump", "halt",   "resume", "return"};
    if (words[0] != "help" && kCommands.count(words[0]) == 0) {
      std::fprintf(stderr,
                   "convoy_gs: unknown command '%s' (commands: task, status, log, report, dump, "
                   "halt, resume, return, help, history, quit)\n",
                   words[0].c_str());
      continue;
    }
    std::vector<std::string> args{"convoy_gs"};
    if (words[0] == "help") {
      args.push_back("--help");
    } else {
      args.insert(args.end(), words.begin(), words.end());
    }
    std::vector<const char*> argv;
    for (const auto& a : args) argv.push_back(a.c_str());
    try {
      run(static_cast<int>(argv.size()), argv.data(), &station, s, true);
    } catch (const std::exception& e) {
      std::fprintf(stderr, "convoy_gs: %s\n", e.what());
    }
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  convoy::install_shutdown_handlers();
  Settings s;
  try {
    return run(argc, argv, nullptr, s, false);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "convoy_gs: %s\n", e.what());
    return 1;
  }
}
