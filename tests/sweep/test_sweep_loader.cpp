#include "convoy/sweep/sweep_loader.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "convoy/common/validation.h"
#include "convoy/sweep/sweep_matrix.h"

namespace convoy::sweep {
namespace {

std::string error_of(const std::string& text) {
  try {
    parse_matrix(text, "m.pbtxt");
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "no error";
}

TEST(SweepLoader, ReadsEveryField) {
  const Matrix m = parse_matrix(R"(
name: "t"
mission: "missions/x.pbtxt"
circuit { name: "own" }
circuit { name: "tri" points: "0,0 : 10,0 : 5,8" }
agents: [5, 7]
seed_first: 4
seed_count: 3
wind_mps: [0, 6.5]
policy: [PD_PSC, BASELINE]
)",
                                "m.pbtxt");
  EXPECT_EQ(m.name, "t");
  EXPECT_EQ(m.mission_path, "missions/x.pbtxt");
  ASSERT_EQ(m.circuits.size(), 2u);
  EXPECT_TRUE(m.circuits[0].points.empty());
  EXPECT_EQ(m.circuits[1].points, (std::vector<Point2>{{0, 0}, {10, 0}, {5, 8}}));
  EXPECT_EQ(m.agents, (std::vector<int>{5, 7}));
  EXPECT_EQ(m.seed_first, 4u);
  EXPECT_EQ(m.seed_count, 3);
  EXPECT_EQ(m.wind_mps, (std::vector<double>{0.0, 6.5}));
  EXPECT_EQ(m.policies, (std::vector<behaviours::Policy>{behaviours::Policy::kPdPsc,
                                                         behaviours::Policy::kBaseline}));
  EXPECT_EQ(expand(m).size(), 2u * 2u * 3u * 2u * 2u);
}

TEST(SweepLoader, DefaultsToTheStressCircuitCalmAndOneSeed) {
  const Matrix m = parse_matrix("circuit { name: \"own\" } agents: 5 policy: PD", "m.pbtxt");
  EXPECT_EQ(m.mission_path, "missions/stress_circuit.pbtxt");
  EXPECT_EQ(m.seed_first, 1u);
  EXPECT_EQ(m.seed_count, 1);
  EXPECT_EQ(m.wind_mps, (std::vector<double>{0.0}));
}

TEST(SweepLoader, ErrorsNameFileLineFieldAndValue) {
  EXPECT_EQ(error_of("circuit { name: \"a\" }\nagents: 5\nagents: 1\npolicy: PD"),
            "m.pbtxt:3: agents[1] = 1: must be in [2, 200]");
  EXPECT_EQ(error_of("agents: 5\npolicy: PD\ncircuit {\n name: \"a\"\n points: \"1,2\"\n}"),
            "m.pbtxt:5: circuit[0].points = 1: needs at least 2 points");
  EXPECT_EQ(
      error_of("circuit { name: \"a\" points: \"1,x\" }\nagents: 5\npolicy: PD").substr(0, 31),
      "m.pbtxt:1: circuit[0].points = ");
  EXPECT_EQ(error_of("circuit { name: \"a\" }\nagents: 5\npolicy: POLICY_UNSPECIFIED"),
            "m.pbtxt:3: policy[0] = 0: not a policy (BASELINE, PD, PD_PSC)");
  EXPECT_EQ(error_of("circuit { name: \"a\" }\nagents: 5\nwind: 3"),
            "m.pbtxt:3:5: Message type \"convoy.sweep_pb.Matrix\" has no field named \"wind\".");
  EXPECT_EQ(error_of("circuit { name: \"a\" }\nagents: 5"),
            "m.pbtxt: policy: a matrix needs at least one policy");
}

TEST(SweepLoader, EveryShippedMatrixLoads) {
  const std::filesystem::path dir = std::filesystem::path(CONVOY_SOURCE_DIR) / "missions/sweep";
  int count = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    if (entry.path().extension() != ".pbtxt") continue;
    SCOPED_TRACE(entry.path().string());
    EXPECT_NO_THROW(load_matrix(entry.path().string()));
    ++count;
  }
  EXPECT_GE(count, 4);
}

}  // namespace
}  // namespace convoy::sweep
