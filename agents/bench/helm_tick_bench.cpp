// One helm tick with four behaviours that all produce objectives: waypoint, ConvoyPD follower
// (with a queued trail), collision avoidance with four contacts in range, and the operating
// region in recover mode with the vehicle outside; avoidance with the straight-line CPA and
// with the turn model. Goal: <= 200 us per tick.

#include <benchmark/benchmark.h>

#include <memory>
#include <vector>

#include "convoy/behaviours/collision_avoidance.h"
#include "convoy/behaviours/convoy_pd.h"
#include "convoy/behaviours/op_region.h"
#include "convoy/behaviours/waypoint.h"
#include "convoy/helm/helm.h"

namespace {

using namespace convoy;

// state.range(0): collision avoidance's turn rate, deg/s (0: straight-line CPA).
void BM_HelmTickFourBehaviours(benchmark::State& state) {
  helm::Helm h;
  behaviours::WaypointParams wp;
  wp.points = {{0.0, 100.0}, {100.0, 100.0}};
  h.add(std::make_unique<behaviours::BhvWaypoint>("waypoint", wp));
  auto* pd = h.add(
      std::make_unique<behaviours::BhvConvoyPd>("convoy_pd", "me", behaviours::ConvoyPdParams{}));
  pd->make_follower("lead", 1);
  for (std::uint64_t i = 0; i < 30; ++i) {
    fleet::TrajectoryPoint p;
    p.sender = "lead";
    p.recipient = "me";
    p.seq = i;
    p.x_m = 0.0;
    p.y_m = 3.0 + static_cast<double>(i);
    p.speed_mps = 1.2;
    pd->receive_point(p);
  }
  behaviours::CollisionAvoidanceParams avoid;
  avoid.turn_rate_degps = static_cast<double>(state.range(0));
  h.add(std::make_unique<behaviours::BhvCollisionAvoidance>("collision_avoidance", avoid));
  behaviours::OpRegionParams region;
  region.polygon = {{10.0, 10.0}, {50.0, 10.0}, {50.0, 50.0}, {10.0, 50.0}};
  region.mode = behaviours::OpRegionMode::kRecover;
  region.arm_on_entry = false;
  h.add(std::make_unique<behaviours::BhvOpRegion>("op_region", region));

  std::vector<helm::Contact> contacts = {{"lead", 0.0, 35.0, 0.0, 1.2, 0.0},
                                         {"c1", 6.0, 8.0, 270.0, 1.0, 0.0},
                                         {"c2", -5.0, 12.0, 90.0, 0.8, 0.0},
                                         {"c3", 3.0, -9.0, 10.0, 1.3, 0.0}};
  helm::HelmContext ctx;
  ctx.nav = {0.0, 0.0, 0.0, 1.1, 0.0, 0.0};
  ctx.contacts = &contacts;
  int objectives = 0;
  for (auto _ : state) {
    const helm::HelmDecision d = h.tick(ctx);
    objectives = d.objectives;
    benchmark::DoNotOptimize(d);
  }
  state.counters["objectives"] = objectives;
}
BENCHMARK(BM_HelmTickFourBehaviours)->Arg(0)->Arg(10)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
