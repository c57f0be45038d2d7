#include "convoy/behaviours/convoy_pd_law.h"

#include <gtest/gtest.h>

#include <vector>

namespace convoy::behaviours {
namespace {

ConvoyPdParams all_gains() {
  ConvoyPdParams p;
  p.nominal_speed_mps = 1.2;
  p.max_speed_mps = 1.5;
  p.ideal_range_m = 7.0;
  p.full_stop_range_m = 3.0;
  p.kp1 = 0.1;
  p.kp2 = 0.02;
  p.kd1 = 0.3;
  p.kd2 = 0.05;
  return p;
}

ConvoyPdParams coupled(int coupling_case) {
  ConvoyPdParams p;
  p.coupling = true;
  p.coupling_case = coupling_case;
  p.kpc_lead = 0.01;
  p.kdc_lead = 0.02;
  p.kpc_trail = 0.05;
  p.kdc_trail = 0.07;
  return p;
}

TEST(PdSpeed, Eq2ClosedFormPositiveErrors) {
  const ConvoyPdParams p = all_gains();
  // u_n + (kp1 + kp2 |r_e|) r_e + (kd1 + kd2 |u_e|) u_e
  const double expected = 1.2 + (0.1 + 0.02 * 2.0) * 2.0 + (0.3 + 0.05 * 0.4) * 0.4;
  EXPECT_NEAR(pd_speed_mps(p, 2.0, 0.4), expected, 1e-12);
  EXPECT_NEAR(pd_speed_mps(p, 2.0, 0.4), 1.608, 1e-12);
}

TEST(PdSpeed, Eq2ClosedFormNegativeErrors) {
  const ConvoyPdParams p = all_gains();
  // The quadratic terms keep the sign of the error: |r_e| r_e < 0 for r_e < 0.
  const double expected = 1.2 + (0.1 + 0.02 * 3.0) * -3.0 + (0.3 + 0.05 * 0.5) * -0.5;
  EXPECT_NEAR(pd_speed_mps(p, -3.0, -0.5), expected, 1e-12);
  EXPECT_NEAR(pd_speed_mps(p, -3.0, -0.5), 0.5575, 1e-12);
  // Mixed signs.
  EXPECT_NEAR(pd_speed_mps(p, -1.0, 0.2), 1.2 - 0.12 + (0.3 + 0.01) * 0.2, 1e-12);
}

TEST(PdSpeed, ZeroErrorsGiveNominalSpeed) {
  EXPECT_DOUBLE_EQ(pd_speed_mps(all_gains(), 0.0, 0.0), 1.2);
}

TEST(PdSpeed, OddSymmetryAboutNominal) {
  const ConvoyPdParams p = all_gains();
  EXPECT_NEAR(pd_speed_mps(p, 2.5, 0.3) - 1.2, -(pd_speed_mps(p, -2.5, -0.3) - 1.2), 1e-12);
}

TEST(Coupling, OffReturnsZero) {
  ConvoyPdParams p = coupled(2);
  p.coupling = false;
  EXPECT_DOUBLE_EQ(coupling_speed_mps(p, 2, {{1, 4.0, 0.5}, {3, -2.0, 0.1}}), 0.0);
  p.coupling_case = 3;
  EXPECT_DOUBLE_EQ(coupling_speed_mps(p, 2, {{1, 4.0, 0.5}, {3, -2.0, 0.1}}), 0.0);
}

TEST(Coupling, NoNeighboursReturnsZero) {
  EXPECT_DOUBLE_EQ(coupling_speed_mps(coupled(2), 2, {}), 0.0);
  EXPECT_DOUBLE_EQ(coupling_speed_mps(coupled(3), 2, {}), 0.0);
}

TEST(Coupling, Case2LeadNeighbourIsAdded) {
  const ConvoyPdParams p = coupled(2);
  EXPECT_NEAR(coupling_speed_mps(p, 3, {{2, 4.0, 0.5}}), 0.01 * 4.0 + 0.02 * 0.5, 1e-12);
}

TEST(Coupling, Case2TrailNeighbourIsSubtracted) {
  const ConvoyPdParams p = coupled(2);
  EXPECT_NEAR(coupling_speed_mps(p, 3, {{4, 2.0, -0.3}}), -(0.05 * 2.0 + 0.07 * -0.3), 1e-12);
}

TEST(Coupling, Case2OnlyDirectNeighboursCount) {
  const ConvoyPdParams p = coupled(2);
  const std::vector<NeighbourState> n = {
      {1, 100.0, 9.0},  // k-2: ignored
      {2, 4.0, 0.5},    // k-1
      {3, 50.0, 5.0},   // own rank: ignored
      {4, 2.0, -0.3},   // k+1
      {5, -70.0, 3.0},  // k+2: ignored
      {6, 80.0, 1.0},   // k+3: ignored
  };
  const double lead = 0.01 * 4.0 + 0.02 * 0.5;
  const double trail = 0.05 * 2.0 + 0.07 * -0.3;
  EXPECT_NEAR(coupling_speed_mps(p, 3, n), lead - trail, 1e-12);
}

TEST(Coupling, Case2OwnRankAndLeaderRankIgnored) {
  const ConvoyPdParams p = coupled(2);
  // Rank 0 is the leader, not a follower: never coupled, even as k-1 of the first follower.
  EXPECT_DOUBLE_EQ(coupling_speed_mps(p, 1, {{0, 10.0, 1.0}, {1, 10.0, 1.0}}), 0.0);
}

TEST(Coupling, Case3SumsEveryFollowerAheadAndBehind) {
  const ConvoyPdParams p = coupled(3);
  const std::vector<NeighbourState> n = {
      {1, 3.0, 0.2}, {2, -1.0, 0.4}, {3, 50.0, 5.0}, {4, 2.0, -0.3}, {6, 1.5, 0.1},
  };
  const double lead = (0.01 * 3.0 + 0.02 * 0.2) + (0.01 * -1.0 + 0.02 * 0.4);
  const double trail = (0.05 * 2.0 + 0.07 * -0.3) + (0.05 * 1.5 + 0.07 * 0.1);
  EXPECT_NEAR(coupling_speed_mps(p, 3, n), lead - trail, 1e-12);
}

TEST(Coupling, Case2AndCase3AgreeWithOnlyDirectNeighbours) {
  const std::vector<NeighbourState> n = {{2, 4.0, 0.5}, {4, 2.0, -0.3}};
  EXPECT_NEAR(coupling_speed_mps(coupled(2), 3, n), coupling_speed_mps(coupled(3), 3, n), 1e-15);
}

TEST(DesiredSpeed, IsEq2PlusCouplingInsideTheClamp) {
  ConvoyPdParams p = coupled(2);
  p.nominal_speed_mps = 1.0;
  p.max_speed_mps = 2.0;
  p.ideal_range_m = 7.0;
  p.kp1 = 0.1;
  p.kp2 = 0.0;
  p.kd1 = 0.2;
  p.kd2 = 0.0;
  const std::vector<NeighbourState> n = {{1, 1.0, 0.0}, {3, 2.0, 0.0}};
  // r_e = 9 - 7 = 2: 1.0 + 0.2 + 0.2*0.1 + 0.01*1 - 0.05*2
  EXPECT_NEAR(convoy_desired_speed_mps(p, 9.0, 0.1, 2, n), 1.0 + 0.2 + 0.02 + 0.01 - 0.1, 1e-12);
}

TEST(DesiredSpeed, ClampsToMaxSpeed) {
  const ConvoyPdParams p = all_gains();
  EXPECT_DOUBLE_EQ(convoy_desired_speed_mps(p, 40.0, 1.0, 1, {}), 1.5);
}

TEST(DesiredSpeed, ClampsToZero) {
  ConvoyPdParams p = all_gains();
  p.full_stop_range_m = 0.5;
  // r_e = 1 - 7 = -6: 1.2 - 0.22*6 - 0.35*1 < 0
  EXPECT_LT(pd_speed_mps(p, -6.0, -1.0), 0.0);
  EXPECT_DOUBLE_EQ(convoy_desired_speed_mps(p, 1.0, -1.0, 1, {}), 0.0);
}

TEST(DesiredSpeed, ZeroAtOrInsideFullStopRange) {
  ConvoyPdParams p = all_gains();
  p.kp1 = 0.0;  // so that Eq. 2 alone would be well above 0 there
  p.kp2 = 0.0;
  EXPECT_DOUBLE_EQ(convoy_desired_speed_mps(p, 3.0, 0.5, 1, {}), 0.0);
  EXPECT_DOUBLE_EQ(convoy_desired_speed_mps(p, 2.0, 0.5, 1, {}), 0.0);
  EXPECT_DOUBLE_EQ(convoy_desired_speed_mps(p, 0.0, 0.5, 1, {}), 0.0);
  EXPECT_GT(convoy_desired_speed_mps(p, 3.01, 0.5, 1, {}), 1.0);
}

TEST(DesiredSpeed, UsesRangeErrorFromIdealRange) {
  const ConvoyPdParams p = all_gains();
  EXPECT_DOUBLE_EQ(convoy_desired_speed_mps(p, 7.0, 0.0, 1, {}), 1.2);
  EXPECT_NEAR(convoy_desired_speed_mps(p, 8.0, 0.0, 1, {}), 1.2 + 0.12, 1e-12);
  EXPECT_NEAR(convoy_desired_speed_mps(p, 5.0, 0.0, 1, {}), 1.2 - (0.1 + 0.04) * 2.0, 1e-12);
}

TEST(Coupling, NeighbourRangeErrorsSaturate) {
  ConvoyPdParams p = coupled(2);
  p.coupling_error_limit_m = 5.0;
  // A trailing neighbour 20 m behind its slot counts as 5 m.
  const std::vector<NeighbourState> far = {{3, 20.0, 0.0}};
  EXPECT_NEAR(coupling_speed_mps(p, 2, far), -0.05 * 5.0, 1e-12);
  const std::vector<NeighbourState> near = {{3, -2.0, 0.0}};
  EXPECT_NEAR(coupling_speed_mps(p, 2, near), -0.05 * -2.0, 1e-12);
}

}  // namespace
}  // namespace convoy::behaviours
