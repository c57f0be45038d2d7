#include "convoy/sweep/sweep_matrix.h"

#include <gtest/gtest.h>

#include <set>

#include "convoy/common/validation.h"

namespace convoy::sweep {
namespace {

using behaviours::Policy;

Matrix two_by_two() {
  Matrix m;
  m.mission_path = "missions/stress_circuit.pbtxt";
  m.circuits = {{"stress", {}}, {"box", {{0, 0}, {10, 0}, {10, 10}}}};
  m.agents = {5, 8};
  m.seed_first = 3;
  m.seed_count = 2;
  m.wind_mps = {0.0, 6.0};
  m.policies = {Policy::kPdPsc, Policy::kBaseline};
  return m;
}

TEST(SweepMatrix, ExpandsEveryCombinationOnceInReportOrder) {
  const Matrix m = two_by_two();
  const std::vector<Cell> cells = expand(m);
  ASSERT_EQ(cells.size(), 2u * 2u * 2u * 2u * 2u);
  std::set<std::string> labels;
  for (const Cell& c : cells) labels.insert(cell_label(m, c));
  EXPECT_EQ(labels.size(), cells.size());
  EXPECT_EQ(cell_label(m, cells.front()), "stress/n5/s3/w0/pd_psc");
  EXPECT_EQ(cell_label(m, cells[1]), "stress/n5/s3/w0/baseline");
  EXPECT_EQ(cell_label(m, cells[2]), "stress/n5/s3/w6/pd_psc");
  EXPECT_EQ(cell_label(m, cells.back()), "box/n8/s4/w6/baseline");
}

TEST(SweepMatrix, RerunCommandNamesEverythingTheCellDependsOn) {
  const Matrix m = two_by_two();
  const std::vector<Cell> cells = expand(m);
  EXPECT_EQ(rerun_command(m, cells.front()),
            "build/bin/convoy_bench --mission missions/stress_circuit.pbtxt --agents 5 --seed 3 "
            "--random-starts --policy pd_psc --wind-mps 0");
  EXPECT_EQ(rerun_command(m, cells.back()),
            "build/bin/convoy_bench --mission missions/stress_circuit.pbtxt --waypoints "
            "\"0,0:10,0:10,10\" --agents 8 --seed 4 --random-starts --policy baseline "
            "--wind-mps 6");
}

std::string error_of(const Matrix& m) {
  try {
    m.validate();
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "no error";
}

TEST(SweepMatrix, ValidationNamesTheFieldAndValue) {
  EXPECT_EQ(error_of(two_by_two()), "no error");
  Matrix m = two_by_two();
  m.circuits[1].name = "stress";
  EXPECT_EQ(error_of(m), "circuit[1].name = \"stress\": declared twice");
  m = two_by_two();
  m.circuits[0].name = "a b";
  EXPECT_EQ(error_of(m), "circuit[0].name = \"a b\": not a name ([A-Za-z0-9_-], 1-64)");
  m = two_by_two();
  m.circuits[1].points = {{1, 2}};
  EXPECT_EQ(error_of(m), "circuit[1].points = 1: needs at least 2 points");
  m = two_by_two();
  m.agents = {5, 1};
  EXPECT_EQ(error_of(m), "agents[1] = 1: must be in [2, 200]");
  m = two_by_two();
  m.seed_count = 0;
  EXPECT_EQ(error_of(m), "seed_count = 0: must be in [1, 10000]");
  m = two_by_two();
  m.wind_mps = {-1};
  EXPECT_EQ(error_of(m), "wind_mps[0] = -1: must be in [0, 30]");
  m = two_by_two();
  m.policies.clear();
  EXPECT_EQ(error_of(m), "policy: a matrix needs at least one policy");
  m = two_by_two();
  m.circuits.clear();
  EXPECT_EQ(error_of(m), "circuit: a matrix needs at least one circuit");
}

}  // namespace
}  // namespace convoy::sweep
