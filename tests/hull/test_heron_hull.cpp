#include "convoy/hull/heron_hull.h"

#include <gtest/gtest.h>

#include <cmath>

#include "convoy/common/angles.h"

namespace convoy::hull {
namespace {

const EnvironmentSample kCalm{};

HullState run(const HeronHull& hull, HullState s, const ThrusterCommand& cmd, double t_s,
              double dt_s, const EnvironmentSample& env = kCalm) {
  const int steps = static_cast<int>(std::lround(t_s / dt_s));
  for (int i = 0; i < steps; ++i) s = hull.step(s, cmd, env, dt_s);
  return s;
}

TEST(HeronHull, SteadySurgeIsTheRootOfThrustEqualsDrag) {
  const HeronParams p;
  const HeronHull hull(p);
  for (double zeta : {30.0, 68.0, 100.0}) {
    // Closed form, independent of the model code: 2 F(zeta) = bl u + bq u^2.
    const double f =
        std::min(p.thrust_force_limit_n,
                 p.thrust_fwd_lin_n_per_pct * zeta + p.thrust_fwd_quad_n_per_pct2 * zeta * zeta);
    const double bl = p.damping_surge_lin_n_s_per_m, bq = p.damping_surge_quad_n_s2_per_m2;
    const double expected = (-bl + std::sqrt(bl * bl + 8.0 * bq * f)) / (2.0 * bq);
    EXPECT_NEAR(hull.steady_surge_speed_mps(zeta), expected, 1e-12);
    const HullState s = run(hull, HullState{}, {zeta, zeta}, 60.0, 0.02);
    EXPECT_NEAR(s.u_mps, expected, 1e-6) << "zeta " << zeta;
  }
  // Calibration target: the real Heron's ~1.7 m/s to the helm's 2.0 m/s.
  EXPECT_GE(hull.steady_surge_speed_mps(100.0), 1.7);
  EXPECT_LE(hull.steady_surge_speed_mps(100.0), 2.0);
}

TEST(HeronHull, EqualInputsGiveNoYaw) {
  const HeronHull hull{HeronParams{}};
  HullState s;
  s.psi_rad = deg_to_rad(30.0);
  s = run(hull, s, {70.0, 70.0}, 30.0, 0.02);
  EXPECT_EQ(s.r_radps, 0.0);
  EXPECT_EQ(s.v_mps, 0.0);
  EXPECT_NEAR(s.psi_rad, deg_to_rad(30.0), 1e-15);
  // Travelled along the heading: east/north ratio = tan(30 deg).
  EXPECT_NEAR(s.x_m / s.y_m, std::tan(deg_to_rad(30.0)), 1e-12);
}

TEST(HeronHull, DifferentialInputsTurnTheRightWay) {
  const HeronHull hull{HeronParams{}};
  const HullState left_strong = run(hull, HullState{}, {80.0, 40.0}, 5.0, 0.02);
  EXPECT_GT(left_strong.r_radps, 0.0);  // heading increases: turning to starboard
  EXPECT_GT(left_strong.x_m, 0.0);      // from north, a starboard turn heads east
  const HullState right_strong = run(hull, HullState{}, {40.0, 80.0}, 5.0, 0.02);
  EXPECT_LT(right_strong.r_radps, 0.0);
  EXPECT_LT(right_strong.x_m, 0.0);
  // Mirror symmetry.
  EXPECT_NEAR(left_strong.x_m, -right_strong.x_m, 1e-9);
  EXPECT_NEAR(left_strong.y_m, right_strong.y_m, 1e-9);
}

TEST(HeronHull, Rk4ErrorFallsSixteenfoldWhenDtHalves) {
  const HeronHull hull{HeronParams{}};
  HullState s0;  // a smooth turning manoeuvre; actuators already at the command
  s0.u_mps = 1.0;
  s0.v_mps = -0.02;
  s0.r_radps = 0.05;
  s0.zeta_left_pct = 70.0;
  s0.zeta_right_pct = 40.0;
  const ThrusterCommand cmd{70.0, 40.0};
  const StateVector ref = to_vector(run(hull, s0, cmd, 4.0, 0.0005));
  double errors[3];
  const double dts[3] = {0.2, 0.1, 0.05};
  for (int i = 0; i < 3; ++i) errors[i] = (to_vector(run(hull, s0, cmd, 4.0, dts[i])) - ref).norm();
  EXPECT_NEAR(errors[0] / errors[1], 16.0, 3.0);
  EXPECT_NEAR(errors[1] / errors[2], 16.0, 3.0);
}

TEST(HeronHull, BodyToWorldRotation) {
  HeronParams p;
  const HeronHull hull(p);
  const auto velocity = [&](double heading_deg, double u, double v) {
    HullState s;
    s.psi_rad = deg_to_rad(heading_deg);
    s.u_mps = u;
    s.v_mps = v;
    const StateVector d = hull.derivative(s, {}, kCalm);
    return std::pair{d(0), d(1)};
  };
  auto [e, n] = velocity(0.0, 1.0, 0.0);  // north
  EXPECT_NEAR(e, 0.0, 1e-15);
  EXPECT_NEAR(n, 1.0, 1e-15);
  std::tie(e, n) = velocity(90.0, 1.0, 0.0);  // east
  EXPECT_NEAR(e, 1.0, 1e-15);
  EXPECT_NEAR(n, 0.0, 1e-15);
  std::tie(e, n) = velocity(0.0, 0.0, 1.0);  // starboard of north is east
  EXPECT_NEAR(e, 1.0, 1e-15);
  EXPECT_NEAR(n, 0.0, 1e-15);
  std::tie(e, n) = velocity(90.0, 0.0, 1.0);  // starboard of east is south
  EXPECT_NEAR(e, 0.0, 1e-15);
  EXPECT_NEAR(n, -1.0, 1e-15);
  std::tie(e, n) = velocity(225.0, 2.0, 0.0);
  EXPECT_NEAR(e, -std::sqrt(2.0), 1e-12);
  EXPECT_NEAR(n, -std::sqrt(2.0), 1e-12);
}

TEST(HeronHull, ZeroInputDecaysToRest) {
  const HeronHull hull{HeronParams{}};
  HullState s;
  s.u_mps = 1.5;
  s.v_mps = 0.3;
  s.r_radps = 0.4;
  s.zeta_left_pct = 60.0;
  s.zeta_right_pct = 20.0;
  s = run(hull, s, {0.0, 0.0}, 60.0, 0.02);
  EXPECT_LT(std::abs(s.u_mps), 1e-4);
  EXPECT_LT(std::abs(s.v_mps), 1e-4);
  EXPECT_LT(std::abs(s.r_radps), 1e-4);
  EXPECT_LT(std::abs(s.zeta_left_pct), 1e-9);
}

TEST(HeronHull, PassiveHullDriftsWithTheCurrent) {
  const HeronHull hull{HeronParams{}};
  EnvironmentSample env;
  env.current_east_mps = 0.3;
  env.current_north_mps = -0.2;
  HullState s;
  s.psi_rad = deg_to_rad(70.0);
  s = run(hull, s, {0.0, 0.0}, 50.0, 0.02, env);
  EXPECT_NEAR(s.x_m, 0.3 * 50.0, 1e-9);
  EXPECT_NEAR(s.y_m, -0.2 * 50.0, 1e-9);
  EXPECT_NEAR(s.u_mps, 0.0, 1e-12);  // no motion through the water
  const HullKinematics k = hull.kinematics(s, env);
  EXPECT_NEAR(k.speed_over_ground_mps, std::hypot(0.3, 0.2), 1e-12);
  EXPECT_NEAR(k.course_over_ground_deg, bearing_deg(0.3, -0.2), 1e-9);
}

TEST(HeronHull, WindPushesDownwindAndTheBowFallsOff) {
  const HeronHull hull{HeronParams{}};
  EnvironmentSample env;
  env.wind_east_mps = 6.0;  // from the west
  HullState s;              // heading north, beam-on to the wind
  s = run(hull, s, {0.0, 0.0}, 20.0, 0.02, env);
  EXPECT_GT(s.x_m, 0.5);      // drifted east
  EXPECT_GT(s.r_radps, 0.0);  // centre of pressure ahead: bow falls off downwind (to east)
}

TEST(HeronHull, CommandsAreClampedAndNonFiniteIsZero) {
  HeronParams forward_only;
  forward_only.allow_reverse = false;
  const HeronHull hull{forward_only};
  const ThrusterCommand c = hull.clamp_command({150.0, -20.0});
  EXPECT_EQ(c.left_pct, 100.0);
  EXPECT_EQ(c.right_pct, 0.0);
  const ThrusterCommand n = hull.clamp_command({NAN, INFINITY});
  EXPECT_EQ(n.left_pct, 0.0);
  EXPECT_EQ(n.right_pct, 0.0);
  const HeronParams rev;  // the M300 reverses
  EXPECT_EQ(HeronHull(rev).clamp_command({-150.0, -20.0}).left_pct, -100.0);
  EXPECT_EQ(HeronHull(rev).clamp_command({-150.0, -20.0}).right_pct, -20.0);
}

TEST(HeronHull, PaperCoriolisDampsYawWithSpeed) {
  HeronParams paper;
  HeronParams skew = paper;
  skew.coriolis = CoriolisForm::kSkewSymmetric;
  HullState s;
  s.u_mps = 1.2;
  s.r_radps = 0.2;
  const double rdot_paper = HeronHull(paper).derivative(s, {}, kCalm)(5);
  const double rdot_skew = HeronHull(skew).derivative(s, {}, kCalm)(5);
  // The difference is exactly m1 * u * r / I_z.
  EXPECT_NEAR(rdot_skew - rdot_paper, paper.mass_surge_kg * 1.2 * 0.2 / paper.inertia_yaw_kg_m2,
              1e-12);
}

}  // namespace
}  // namespace convoy::hull
