#include "convoy/sweep/sweep_run.h"

#include <gtest/gtest.h>

#include <string>

#include "convoy/mission/mission_loader.h"

namespace convoy::sweep {
namespace {

TEST(SweepRun, ACellsFiguresDoNotDependOnTheThreadsOrTheOrder) {
  const mission::MissionConfig base =
      mission::load_mission(std::string(CONVOY_SOURCE_DIR) + "/missions/stress_circuit.pbtxt");
  Matrix m;
  m.mission_path = "missions/stress_circuit.pbtxt";
  // One short lap of a small box keeps the test quick.
  m.circuits = {{"box", {{40, -40}, {60, -70}, {20, -90}}}};
  m.agents = {3};
  m.seed_first = 2;
  m.seed_count = 2;
  m.policies = {behaviours::Policy::kPdPsc};
  mission::MissionConfig one_lap = base;
  one_lap.waypoint.laps = 1;
  const std::vector<Cell> cells = expand(m);
  std::size_t calls = 0;
  const auto serial = run_cells(m, one_lap, cells, 1, [&](std::size_t done, std::size_t total) {
    ++calls;
    EXPECT_EQ(done, calls);
    EXPECT_EQ(total, cells.size());
  });
  EXPECT_EQ(calls, cells.size());
  const std::vector<Cell> reversed(cells.rbegin(), cells.rend());
  const auto parallel = run_cells(m, one_lap, reversed, 2, nullptr);
  ASSERT_EQ(serial.size(), 2u);
  for (std::size_t i = 0; i < serial.size(); ++i) {
    const CellResult& a = serial[i];
    const CellResult& b = parallel[serial.size() - 1 - i];
    EXPECT_TRUE(a.error.empty()) << a.error;
    EXPECT_EQ(a.cell.seed, b.cell.seed);
    EXPECT_EQ(a.ptic_all, b.ptic_all);
    EXPECT_EQ(a.I_s, b.I_s);
    EXPECT_EQ(a.min_separation_m, b.min_separation_m);
    EXPECT_EQ(a.collisions, b.collisions);
  }
  EXPECT_NE(serial[0].min_separation_m, serial[1].min_separation_m);  // seeds differ
}

TEST(SweepRun, ARunThatThrowsIsReportedNotFatal) {
  const mission::MissionConfig base =
      mission::load_mission(std::string(CONVOY_SOURCE_DIR) + "/missions/stress_circuit.pbtxt");
  Matrix m;
  m.circuits = {{"far", {{1e9, 0}, {1e9, 10}}}};  // outside every coordinate rule
  m.agents = {3};
  m.policies = {behaviours::Policy::kPd};
  const CellResult r = run_cell(m, base, expand(m).front());
  EXPECT_FALSE(r.error.empty());
}

}  // namespace
}  // namespace convoy::sweep
