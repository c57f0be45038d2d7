#include "convoy/hull/environment.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "convoy/common/validation.h"

namespace convoy::hull {
namespace {

TEST(Environment, OffByDefault) {
  Environment env(EnvironmentParams{});
  env.advance(1.0);
  const EnvironmentSample& s = env.sample();
  EXPECT_EQ(s.current_east_mps, 0.0);
  EXPECT_EQ(s.current_north_mps, 0.0);
  EXPECT_EQ(s.wind_east_mps, 0.0);
  EXPECT_EQ(s.wind_north_mps, 0.0);
}

TEST(Environment, SteadyWindBlowsAwayFromItsSource) {
  EnvironmentParams p;
  p.wind_mean_speed_mps = 5.0;
  p.wind_from_deg = 90.0;  // from the east: air moves west
  Environment env(p);
  EXPECT_NEAR(env.sample().wind_east_mps, -5.0, 1e-12);
  EXPECT_NEAR(env.sample().wind_north_mps, 0.0, 1e-12);
}

TEST(Environment, GustsAreSeededWithConfiguredSpread) {
  EnvironmentParams p;
  p.wind_mean_speed_mps = 5.5;
  p.gust_speed_std_mps = 0.75;
  p.gust_time_constant_s = 2.0;
  p.seed = 9;
  Environment a(p), b(p);
  double sum = 0.0, sum_sq = 0.0;
  const int n = 200000;
  for (int i = 0; i < n; ++i) {
    a.advance(0.1);
    b.advance(0.1);
    ASSERT_EQ(a.sample().wind_east_mps, b.sample().wind_east_mps);
    const double w = a.wind_speed_mps();
    sum += w;
    sum_sq += w * w;
  }
  const double mean = sum / n;
  const double std = std::sqrt(sum_sq / n - mean * mean);
  EXPECT_NEAR(mean, 5.5, 0.05);
  EXPECT_NEAR(std, 0.75, 0.05);

  p.seed = 10;
  Environment c(p);
  c.advance(0.1);
  EnvironmentParams q = p;
  q.seed = 9;
  Environment d(q);
  d.advance(0.1);
  EXPECT_NE(c.wind_speed_mps(), d.wind_speed_mps());
}

TEST(EnvironmentParams, BadValuesThrowNamingKey) {
  const auto expect_key = [](EnvironmentParams p, const std::string& key) {
    try {
      p.validate();
      ADD_FAILURE() << key << " did not throw";
    } catch (const ConfigError& e) {
      EXPECT_EQ(std::string(e.what()).rfind(key + " = ", 0), 0u) << e.what();
    }
  };
  EnvironmentParams p;
  p.current_east_mps = NAN;
  expect_key(p, "environment.current_east_mps");
  p = {};
  p.current_north_mps = 9.0;
  expect_key(p, "environment.current_north_mps");
  p = {};
  p.wind_mean_speed_mps = -1.0;
  expect_key(p, "environment.wind_mean_speed_mps");
  p = {};
  p.wind_from_deg = INFINITY;
  expect_key(p, "environment.wind_from_deg");
  p = {};
  p.gust_speed_std_mps = -0.1;
  expect_key(p, "environment.gust_speed_std_mps");
  p = {};
  p.gust_direction_std_deg = 400.0;
  expect_key(p, "environment.gust_direction_std_deg");
  p = {};
  p.gust_time_constant_s = 0.0;
  expect_key(p, "environment.gust_time_constant_s");
  p = {};
  p.air_density_kg_m3 = -1.0;
  expect_key(p, "environment.air_density_kg_m3");
}

}  // namespace
}  // namespace convoy::hull
