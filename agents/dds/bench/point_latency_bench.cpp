// point_latency_bench: trajectory-point latency leader -> first follower over DDS on this
// machine, through the same DdsFleetPort and QoS profiles as convoy_agent, in two processes.
// The leader stamps each point with CLOCK_MONOTONIC (in seed_time_s); the follower, blocked
// on the port's wait set as an agent would be, takes it and records now - stamp. Prints
// p50 / p99 / p99.9 / max over the points and the count lost (must be 0: the stream is
// reliable). The follower waits as long as the stream takes, plus a margin for discovery.

#include <spawn.h>
#include <sys/wait.h>
#include <time.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <thread>
#include <vector>

#include "convoy/dds/dds_fleet_port.h"
#include "convoy/dds/network_emulation.h"
#include "convoy/dds/topics.h"

extern char** environ;

namespace {

double monotonic_s() {
  timespec ts{};
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

int follower(const convoy::dds::QosLibrary& qos, const convoy::dds::DdsOptions& dds, int count,
             double timeout_s) {
  // Without a sim clock an emulated network runs at warp 1 from sim time 0.
  const auto network = convoy::dds::NetworkEmulation::from_options(dds, "ben");
  convoy::dds::Participant p(qos, dds.fleet_domain(), "latency_follower", nullptr, network.get());
  convoy::dds::DdsFleetPort port(p, "ben", convoy::dds::FleetEndpoint::kVehicle);
  std::vector<double> latency_us;
  const double give_up = monotonic_s() + timeout_s;
  while (static_cast<int>(latency_us.size()) < count && monotonic_s() < give_up) {
    port.wait_for_data(0.1);
    const double now = monotonic_s();
    for (const auto& m : port.take_inbox()) {
      if (const auto* pt = std::get_if<convoy::fleet::TrajectoryPoint>(&m)) {
        if (pt->recipient == "ben") latency_us.push_back(1e6 * (now - pt->seed_time_s));
      }
    }
  }
  if (latency_us.empty()) {
    std::printf("point latency: no point received\n");
    return 1;
  }
  std::sort(latency_us.begin(), latency_us.end());
  auto pct = [&](double q) {
    return latency_us[std::min(
        latency_us.size() - 1,
        static_cast<std::size_t>(q * static_cast<double>(latency_us.size())))];
  };
  std::printf(
      "point latency leader -> follower (%zu points, %s): p50 %.0f us, p99 %.0f us, p99.9 %.0f "
      "us, max %.0f us, lost %d\n",
      latency_us.size(), qos.participant_profile().c_str(), pct(0.50), pct(0.99), pct(0.999),
      latency_us.back(), count - static_cast<int>(latency_us.size()));
  return static_cast<int>(latency_us.size()) == count ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Trajectory-point latency leader -> first follower over DDS (two processes)"};
  int count = 2000;
  double rate_hz = 100.0;
  bool as_follower = false;
  convoy::dds::DdsOptions dds;
  dds.domain = 90;
  app.add_option("--count", count, "points to send")
      ->check(CLI::Range(1, 10'000'000))
      ->capture_default_str();
  app.add_option("--rate-hz", rate_hz, "points per second")
      ->check(CLI::Range(0.1, 100'000.0))
      ->capture_default_str();
  app.add_flag("--follower", as_follower, "(internal) run the follower side");
  convoy::dds::add_dds_options(app, dds);
  CLI11_PARSE(app, argc, argv);
  try {
    // The leader speaks as abe and the follower as ben (their enclaves under --secure).
    dds.default_identity(as_follower ? "ben" : "abe");
    const auto qos = convoy::dds::QosLibrary::load(dds, convoy::dds::all_roles());
    // The stream lasts count / rate; discovery and a loaded machine get a minute more.
    if (as_follower) return follower(qos, dds, count, count / rate_hz + 60.0);

    std::vector<std::string> args = {argv[0],
                                     "--follower",
                                     "--count",
                                     std::to_string(count),
                                     "--rate-hz",
                                     std::to_string(rate_hz),
                                     "--domain",
                                     std::to_string(dds.domain),
                                     "--participant-profile",
                                     dds.participant_profile};
    if (!dds.qos_file.empty()) args.insert(args.end(), {"--qos", dds.qos_file});
    if (!dds.qos_set.empty()) args.insert(args.end(), {"--qos-set", dds.qos_set});
    if (!dds.network_scenario.empty()) {
      args.insert(args.end(), {"--network-scenario", dds.network_scenario});
    }
    if (!dds.secure_keystore.empty()) args.insert(args.end(), {"--secure", dds.secure_keystore});
    std::vector<char*> cargs;
    for (auto& a : args) cargs.push_back(a.data());
    cargs.push_back(nullptr);
    pid_t child = 0;
    if (posix_spawn(&child, "/proc/self/exe", nullptr, nullptr, cargs.data(), environ) != 0) {
      std::fprintf(stderr, "point_latency_bench: cannot start the follower process\n");
      return 1;
    }
    int code = 1;
    {
      const auto network = convoy::dds::NetworkEmulation::from_options(dds, "abe");
      convoy::dds::Participant p(qos, dds.fleet_domain(), "latency_leader", nullptr, network.get());
      convoy::dds::DdsFleetPort port(p, "abe", convoy::dds::FleetEndpoint::kVehicle);
      for (int i = 0; i < 500 && port.matched_point_readers() < 2; ++i) {
        std::this_thread::sleep_for(std::chrono::milliseconds(10));
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(500));
      const auto period = std::chrono::duration<double>(1.0 / rate_hz);
      auto next = std::chrono::steady_clock::now();
      for (int i = 0; i < count; ++i) {
        next += std::chrono::duration_cast<std::chrono::steady_clock::duration>(period);
        std::this_thread::sleep_until(next);
        convoy::fleet::TrajectoryPoint pt{
            "abe", "ben", 1,  static_cast<std::uint64_t>(i), 1.0 * i, 2.0, monotonic_s(),
            1.2,   90.0,  0.0};
        port.publish(pt);
        port.take_inbox();  // as an agent's tick would: retries, own samples
      }
      int status = 0;
      waitpid(child, &status, 0);
      code = WIFEXITED(status) ? WEXITSTATUS(status) : 1;
    }
    return code;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "point_latency_bench: %s\n", e.what());
    return 1;
  }
}
