#include "convoy/sweep/sweep_summary.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "convoy/sweep/sweep_report.h"

namespace convoy::sweep {
namespace {

using behaviours::Policy;

CellResult result(Policy p, std::uint64_t seed, double ptic, double sep, int collisions = 0) {
  CellResult r;
  r.cell.policy = p;
  r.cell.agents = 5;
  r.cell.seed = seed;
  r.formed = true;
  r.ptic_all = ptic;
  r.I_s = 0.95;
  r.I_t = 1.0;
  r.min_separation_m = sep;
  r.collisions = collisions;
  r.max_string_ratio = 1.0;
  r.min_separation_t_s = 41.5;
  r.closest_pair = "a-b";
  return r;
}

TEST(SweepStats, PercentilesInterpolateBetweenOrderStatistics) {
  const Stats s = stats_of({4.0, 0.0, 2.0, 1.0, 3.0});
  EXPECT_EQ(s.n, 5u);
  EXPECT_DOUBLE_EQ(s.mean, 2.0);
  EXPECT_DOUBLE_EQ(s.min, 0.0);
  EXPECT_DOUBLE_EQ(s.max, 4.0);
  EXPECT_DOUBLE_EQ(s.p50, 2.0);
  EXPECT_DOUBLE_EQ(s.p5, 0.2);  // 0.05 x 4 = 0.2 of the way from 0 to 1
  EXPECT_DOUBLE_EQ(s.p95, 3.8);
}

TEST(SweepStats, NonFiniteValuesAreCountedNotAveraged) {
  const Stats s = stats_of({1.0, std::numeric_limits<double>::infinity(), 3.0, std::nan("")});
  EXPECT_EQ(s.n, 2u);
  EXPECT_EQ(s.non_finite, 2u);
  EXPECT_DOUBLE_EQ(s.mean, 2.0);
  const Stats none = stats_of({});
  EXPECT_EQ(none.n, 0u);
  EXPECT_EQ(none.mean, 0.0);
}

TEST(SweepSummary, CountsCollisionsNearMissesAndBinsSeparation) {
  std::vector<CellResult> results = {
      result(Policy::kPdPsc, 1, 0.8, 4.5), result(Policy::kBaseline, 1, 0.1, 3.0),
      result(Policy::kPdPsc, 2, 0.6, 1.5), result(Policy::kPdPsc, 3, 0.7, 0.4, 2),
      result(Policy::kPdPsc, 4, 0.9, 2.0),
  };
  results.push_back(result(Policy::kPdPsc, 5, 0.0, 0.0));
  results.back().error = "boom";
  results[4].formed = false;
  const std::vector<PolicySummary> s = summarize(results, 3);
  ASSERT_EQ(s.size(), 2u);
  EXPECT_EQ(s[0].policy, Policy::kPdPsc);  // order of first appearance
  EXPECT_EQ(s[1].policy, Policy::kBaseline);
  const PolicySummary& pd = s[0];
  EXPECT_EQ(pd.cells, 5u);
  EXPECT_EQ(pd.failed, 1u);
  EXPECT_EQ(pd.not_formed, 1u);
  EXPECT_EQ(pd.ptic_all.n, 4u);
  EXPECT_DOUBLE_EQ(pd.ptic_all.mean, 0.75);
  EXPECT_EQ(pd.collisions, 2);
  EXPECT_EQ(pd.cells_with_collision, 1u);
  EXPECT_EQ(pd.near_misses, 2u);  // 1.5 m and 0.4 m; 2.0 m is not below 2 m
  EXPECT_EQ(pd.separation_histogram, (std::vector<std::size_t>{1, 1, 1, 0, 1}));
  // Failed runs first, then the lowest.
  EXPECT_EQ(pd.worst_ptic, (std::vector<std::size_t>{5, 2, 3}));
  EXPECT_EQ(pd.worst_separation, (std::vector<std::size_t>{5, 3, 2}));
  EXPECT_EQ(s[1].cells, 1u);
  EXPECT_EQ(s[1].near_misses, 0u);
  EXPECT_EQ(pd.max_formed_string_ratio.n, 4u);
}

// The string ratio once formed: the worst over the cells that formed, and a count of those that
// never had every follower in range at once.
TEST(SweepReport, GivesTheFormedStringRatioAndCountsConvoysThatNeverFormed) {
  std::vector<CellResult> results = {result(Policy::kPdPsc, 1, 0.8, 4.5),
                                     result(Policy::kPdPsc, 2, 0.0, 4.0),
                                     result(Policy::kPdPsc, 3, 0.7, 4.0)};
  results[0].max_formed_string_ratio = 1.4;
  results[1].max_formed_string_ratio = std::numeric_limits<double>::infinity();
  results[2].max_formed_string_ratio = 0.9;
  Matrix m;
  m.name = "t";
  m.mission_path = "missions/stress_circuit.pbtxt";
  m.circuits = {{"stress", {}}};
  m.agents = {5};
  m.policies = {Policy::kPdPsc};
  const std::vector<PolicySummary> s = summarize(results, 3);
  EXPECT_DOUBLE_EQ(s[0].max_formed_string_ratio.max, 1.4);
  EXPECT_EQ(s[0].max_formed_string_ratio.non_finite, 1u);
  const std::string md = report_markdown(m, results, s);
  EXPECT_NE(md.find("| 1.40 (1 never all in range) |"), std::string::npos) << md;
}

TEST(SweepReport, NamesEveryPolicyAndTheWorstCellsWithTheirCommands) {
  Matrix m;
  m.name = "t";
  m.mission_path = "missions/stress_circuit.pbtxt";
  m.circuits = {{"stress", {}}};
  m.agents = {5};
  m.policies = {Policy::kPdPsc, Policy::kBaseline};
  const std::vector<CellResult> results = {result(Policy::kPdPsc, 1, 0.8, 1.2, 1),
                                           result(Policy::kBaseline, 1, 0.1, 3.0)};
  const auto summaries = summarize(results);
  const std::string md = report_markdown(m, results, summaries);
  EXPECT_NE(md.find("| pd_psc | 1 | 0 | 0 | 0.800 |"), std::string::npos) << md;
  EXPECT_NE(md.find("| baseline |"), std::string::npos);
  EXPECT_NE(md.find("`stress/n5/s1/w0/pd_psc`: PTIC(all) 0.800, I_s 0.950, min sep 1.20 m (a-b "
                    "at t = 41.5 s), collisions 1"),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("--agents 5 --seed 1 --random-starts --policy pd_psc"), std::string::npos);
  const nlohmann::json j = report_json(m, results, summaries);
  ASSERT_EQ(j["cells"].size(), 2u);
  EXPECT_EQ(j["cells"][0]["label"], "stress/n5/s1/w0/pd_psc");
  EXPECT_EQ(j["summary"][0]["near_misses"], 1);
  EXPECT_EQ(j["summary"][0]["separation_histogram"]["1-2 m"], 1);
}

}  // namespace
}  // namespace convoy::sweep
