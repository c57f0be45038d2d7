#include "convoy/hull/thrust_model.h"

#include <gtest/gtest.h>

#include <stdexcept>
#include <vector>

#include "convoy/hull/heron_params.h"

namespace convoy::hull {
namespace {

TEST(FitThrustCurve, RecoversExactQuadratic) {
  const std::vector<double> z{0, 10, 25, 50, 100};
  std::vector<double> f;
  for (double zi : z) f.push_back(0.3 * zi + 0.002 * zi * zi);
  const ThrustCurve c = fit_thrust_curve(z, f);
  EXPECT_NEAR(c.lin_n_per_pct, 0.3, 1e-12);
  EXPECT_NEAR(c.quad_n_per_pct2, 0.002, 1e-14);
}

TEST(FitThrustCurve, HeronTableGivesTheDefaultParams) {
  const ThrustCurve fwd = fit_thrust_curve(kHeronForwardZetaPct, kHeronForwardForceN);
  const ThrustCurve rev = fit_thrust_curve(kHeronForwardZetaPct, kHeronReverseForceN);
  const HeronParams p;
  EXPECT_NEAR(fwd.lin_n_per_pct, p.thrust_fwd_lin_n_per_pct, 1e-8);
  EXPECT_NEAR(fwd.quad_n_per_pct2, p.thrust_fwd_quad_n_per_pct2, 1e-8);
  EXPECT_NEAR(rev.lin_n_per_pct, p.thrust_rev_lin_n_per_pct, 1e-8);
  EXPECT_NEAR(rev.quad_n_per_pct2, p.thrust_rev_quad_n_per_pct2, 1e-8);
  // Residuals of the fit stay within a few newtons of the table everywhere.
  for (std::size_t i = 0; i < 6; ++i) {
    const double z = kHeronForwardZetaPct[i];
    EXPECT_NEAR(fwd.lin_n_per_pct * z + fwd.quad_n_per_pct2 * z * z, kHeronForwardForceN[i], 3.1)
        << "zeta " << z;
  }
}

TEST(FitThrustCurve, RejectsBadInput) {
  const std::vector<double> z{0, 10};
  const std::vector<double> f{0};
  EXPECT_THROW(fit_thrust_curve(z, f), std::invalid_argument);
  EXPECT_THROW(fit_thrust_curve(std::vector<double>{1.0}, std::vector<double>{1.0}),
               std::invalid_argument);
  // All-zero inputs cannot determine either coefficient.
  EXPECT_THROW(fit_thrust_curve(std::vector<double>{0, 0, 0}, std::vector<double>{1, 2, 3}),
               std::invalid_argument);
}

TEST(ThrusterForce, ForwardReverseAndClip) {
  const ThrustCurve fwd{0.2, 0.001};
  const ThrustCurve rev{0.1, 0.0005};
  EXPECT_DOUBLE_EQ(thruster_force_n(0.0, fwd, rev, 35.0), 0.0);
  EXPECT_DOUBLE_EQ(thruster_force_n(50.0, fwd, rev, 35.0), 0.2 * 50 + 0.001 * 2500);
  EXPECT_DOUBLE_EQ(thruster_force_n(-50.0, fwd, rev, 35.0), -(0.1 * 50 + 0.0005 * 2500));
  EXPECT_DOUBLE_EQ(thruster_force_n(100.0, fwd, rev, 25.0), 25.0);
  EXPECT_DOUBLE_EQ(thruster_force_n(-100.0, fwd, rev, 10.0), -10.0);
}

}  // namespace
}  // namespace convoy::hull
