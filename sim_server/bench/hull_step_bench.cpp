// Cost of one RK4 hull step when many hulls are stepped together (the sim server's inner
// loop). Reports the time per hull-step as the counter "time_per_hull_step". Goal: <= 2 us.

#include <benchmark/benchmark.h>

#include "convoy/hull/hull_fleet.h"

namespace {

void BM_HullFleetStep(benchmark::State& state) {
  const auto hulls = static_cast<std::size_t>(state.range(0));
  convoy::EnvironmentParams env;
  env.wind_mean_speed_mps = 5.0;  // exercise the wind load path too
  env.gust_speed_std_mps = 0.75;
  env.current_east_mps = 0.1;
  convoy::hull::HullFleet fleet(convoy::hull::HeronParams{}, env, convoy::hull::IntegratorParams{});
  for (std::size_t i = 0; i < hulls; ++i) {
    const std::size_t k =
        fleet.add_hull(3.0 * static_cast<double>(i), 0.0, 10.0 * static_cast<double>(i));
    fleet.set_command(k, {60.0 + static_cast<double>(i % 7), 55.0});
  }
  for (auto _ : state) {
    fleet.step();
    benchmark::DoNotOptimize(fleet.state(0));
  }
  // Elapsed seconds per hull-step; the console prints it with an SI prefix (e.g. 180n).
  state.counters["time_per_hull_step"] =
      benchmark::Counter(static_cast<double>(state.iterations()) * static_cast<double>(hulls),
                         benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations()) * static_cast<int64_t>(hulls));
}
BENCHMARK(BM_HullFleetStep)->Arg(1)->Arg(10)->Arg(100)->Arg(1000);

}  // namespace

BENCHMARK_MAIN();
