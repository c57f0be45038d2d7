#include "convoy/metrics/convoy_metrics.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstddef>
#include <functional>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include "convoy/common/angles.h"
#include "convoy/common/validation.h"

namespace convoy::metrics {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// "v<k>", built by appending (GCC 12 warns falsely on "literal" + std::string with -O3).
std::string vehicle_name(int k) {
  std::string name = "v";
  name += std::to_string(k);
  return name;
}

// A track of n samples at t = i * dt_s from a function of the sample index.
VehicleTrack make_track(const std::string& name, int n, double dt_s,
                        const std::function<TrackSample(int)>& at) {
  VehicleTrack track{name, {}};
  for (int i = 0; i < n; ++i) {
    TrackSample s = at(i);
    s.t_s = i * dt_s;
    track.samples.push_back(s);
  }
  return track;
}

// A vehicle driving east along y = lateral_m, at x = x_of(i), 1 m/s, heading 90.
VehicleTrack east_track(const std::string& name, int n, const std::function<double(int)>& x_of,
                        double lateral_m = 0.0) {
  return make_track(name, n, 1.0, [&](int i) {
    return TrackSample{0.0, x_of(i), lateral_m, 90.0, 1.0};
  });
}

// Point at arc s along the closed polygon (repeated), continued backwards along its first
// side for s < 0; heading along the side.
TrackSample on_polygon(const std::vector<std::array<double, 2>>& poly, double s) {
  std::vector<double> side(poly.size());
  double perimeter = 0.0;
  for (std::size_t j = 0; j < poly.size(); ++j) {
    const auto& a = poly[j];
    const auto& b = poly[(j + 1) % poly.size()];
    side[j] = std::hypot(b[0] - a[0], b[1] - a[1]);
    perimeter += side[j];
  }
  std::size_t j = 0;
  double along = s;
  if (s >= 0.0) {
    along = std::fmod(s, perimeter);
    while (along > side[j]) along -= side[j++];
  }
  const auto& a = poly[j];
  const auto& b = poly[(j + 1) % poly.size()];
  const double ux = (b[0] - a[0]) / side[j];
  const double uy = (b[1] - a[1]) / side[j];
  return {0.0, a[0] + along * ux, a[1] + along * uy, bearing_deg(ux, uy), 1.0};
}

std::string error_of(const std::vector<VehicleTrack>& tracks, const MetricsParams& p = {}) {
  try {
    compute_convoy_metrics(tracks, p);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "no throw";
}

TEST(ConvoyMetrics, StraightLineFollowersExactlyBehind) {
  const int n = 101;
  std::vector<VehicleTrack> convoy;
  for (int k = 0; k < 5; ++k) {
    convoy.push_back(east_track(vehicle_name(k), n, [k](int i) { return i - 7.0 * k; }));
  }
  const ConvoyMetrics m = compute_convoy_metrics(convoy, {});
  EXPECT_DOUBLE_EQ(m.leader_path_length_m, 100.0);
  ASSERT_EQ(m.followers.size(), 4u);
  for (const FollowerMetrics& f : m.followers) {
    EXPECT_EQ(f.name, vehicle_name(f.k));
    EXPECT_DOUBLE_EQ(f.path_length_m, 100.0);
    EXPECT_DOUBLE_EQ(f.I_s, (100.0 - 7.0 * f.k) / 100.0);  // Eq. 5 discounts k r_d
    EXPECT_EQ(f.I_t, 1.0);                                 // nobody turned
    EXPECT_EQ(f.ptic, 1.0);
    EXPECT_NEAR(f.max_abs_range_error_m, 0.0, 1e-12);
    EXPECT_NEAR(f.mean_abs_speed_error_mps, 0.0, 1e-12);
    EXPECT_EQ(f.string_stability_ratio, 1.0);
  }
  EXPECT_EQ(m.all_ptic, 1.0);
  EXPECT_EQ(m.all_I_t, 1.0);
  EXPECT_DOUBLE_EQ(m.min_separation_m, 7.0);
  EXPECT_EQ(m.collisions, 0);
  ASSERT_EQ(m.times_s.size(), static_cast<std::size_t>(n));
  ASSERT_EQ(m.series.size(), 4u);
  ASSERT_EQ(m.series[3].size(), static_cast<std::size_t>(n));
  EXPECT_DOUBLE_EQ(m.series[3][50].t_s, 50.0);
  EXPECT_TRUE(m.series[3][50].in_range);
  EXPECT_EQ(m.all_in_range, std::vector<bool>(n, true));
}

TEST(ConvoyMetrics, StraightnessIsOneWhenTheFollowerCoversL0MinusKRd) {
  // 64 m for the leader; follower k covers 64 - 8k m in the same 64 steps (exact in binary).
  MetricsParams p;
  p.ideal_range_m = 8.0;
  std::vector<VehicleTrack> convoy;
  for (int k = 0; k < 4; ++k) {
    const double step = (64.0 - 8.0 * k) / 64.0;
    convoy.push_back(east_track(vehicle_name(k), 65, [step](int i) { return i * step; }));
  }
  const ConvoyMetrics m = compute_convoy_metrics(convoy, p);
  for (const FollowerMetrics& f : m.followers) EXPECT_EQ(f.I_s, 1.0) << "k = " << f.k;
  EXPECT_EQ(m.all_I_s, 1.0);
}

TEST(ConvoyMetrics, TurningIndexOfAZigZag) {
  // Leader swings 80 <-> 100 (20 deg a sample); followers swing 40 deg, the same, or not at all.
  const auto zig = [](double lo, double hi) {
    return [lo, hi](int i) { return TrackSample{0.0, 0.0, 0.0, i % 2 ? hi : lo, 1.0}; };
  };
  const std::vector<VehicleTrack> convoy = {
      make_track("lead", 11, 1.0, zig(80.0, 100.0)), make_track("twice", 11, 1.0, zig(70.0, 110.0)),
      make_track("same", 11, 1.0, zig(80.0, 100.0)), make_track("none", 11, 1.0, zig(90.0, 90.0))};
  const ConvoyMetrics m = compute_convoy_metrics(convoy, {});
  EXPECT_EQ(m.followers[0].I_t, 0.5);
  EXPECT_EQ(m.followers[1].I_t, 1.0);
  EXPECT_EQ(m.followers[2].I_t, kInf);  // the leader turned, it never did
  EXPECT_EQ(m.all_I_t, kInf);
}

TEST(ConvoyMetrics, TurningIndexWrapsEachHeadingChange) {
  // 350 <-> 10 is 20 deg a sample, not 340; 355 <-> 5 is 10 deg.
  const auto zig = [](double lo, double hi) {
    return [lo, hi](int i) { return TrackSample{0.0, 0.0, 0.0, i % 2 ? hi : lo, 1.0}; };
  };
  const std::vector<VehicleTrack> convoy = {make_track("lead", 11, 1.0, zig(350.0, 10.0)),
                                            make_track("f1", 11, 1.0, zig(355.0, 5.0))};
  EXPECT_EQ(compute_convoy_metrics(convoy, {}).followers[0].I_t, 2.0);
}

TEST(ConvoyMetrics, LaggingFollowersAreNeverInRange) {
  // r_e = +5 for follower 1 and +10 for follower 2 at every sample.
  const std::vector<VehicleTrack> convoy = {east_track("lead", 50, [](int i) { return i; }),
                                            east_track("f1", 50, [](int i) { return i - 12.0; }),
                                            east_track("f2", 50, [](int i) { return i - 29.0; })};
  const ConvoyMetrics m = compute_convoy_metrics(convoy, {});
  for (const SeriesPoint& s : m.series[0]) EXPECT_NEAR(s.range_error_m, 5.0, 1e-12);
  EXPECT_EQ(m.followers[0].ptic, 0.0);
  EXPECT_NEAR(m.followers[0].mean_abs_range_error_m, 5.0, 1e-12);
  EXPECT_NEAR(m.followers[0].max_abs_range_error_m, 5.0, 1e-12);
  EXPECT_NEAR(m.followers[1].mean_abs_range_error_m, 10.0, 1e-12);
  EXPECT_EQ(m.followers[0].string_stability_ratio, 1.0);
  EXPECT_NEAR(m.followers[1].string_stability_ratio, 2.0, 1e-12);
  EXPECT_EQ(m.all_ptic, 0.0);
  // Never all in range at once: no formed convoy to be string-stable.
  EXPECT_FALSE(m.formed_s.has_value());
  EXPECT_EQ(m.followers[0].formed_max_abs_range_error_m, 0.0);
  EXPECT_EQ(m.followers[0].formed_string_stability_ratio, 1.0);
  EXPECT_EQ(m.followers[1].formed_string_stability_ratio, kInf);
}

// Formation's errors are the join, not the running convoy's string stability: follower 2
// joins 20 m behind its slot (ratio 20 / 6 over the whole run), then both hold, follower 2
// closer than follower 1 (0.5 once formed).
TEST(ConvoyMetrics, StringStabilityOnceFormedLeavesTheJoinOut) {
  const auto lag1 = [](int i) { return i < 10 ? 6.0 : 2.0; };
  const auto lag2 = [](int i) { return i < 10 ? 20.0 : 1.0; };
  const std::vector<VehicleTrack> convoy = {
      east_track("lead", 40, [](int i) { return i; }),
      east_track("f1", 40, [&](int i) { return i - 7.0 - lag1(i); }),
      east_track("f2", 40, [&](int i) { return i - 14.0 - lag1(i) - lag2(i); })};
  const ConvoyMetrics m = compute_convoy_metrics(convoy, {});
  ASSERT_TRUE(m.formed_s.has_value());
  EXPECT_DOUBLE_EQ(*m.formed_s, 10.0);
  EXPECT_NEAR(m.followers[1].string_stability_ratio, 20.0 / 6.0, 1e-9);
  EXPECT_NEAR(m.followers[0].formed_max_abs_range_error_m, 2.0, 1e-9);
  EXPECT_NEAR(m.followers[1].formed_max_abs_range_error_m, 1.0, 1e-9);
  EXPECT_EQ(m.followers[0].formed_string_stability_ratio, 1.0);
  EXPECT_NEAR(m.followers[1].formed_string_stability_ratio, 0.5, 1e-9);
}

// A dip from t = 20 s: follower 1 drops 3 m back for five samples, follower 2 closes 1.5 m
// on it meanwhile; before that, follower 2 joined 20 m late. Peaks from 20 s on see only the
// dip (ratio 0.5); from 0 they see the join too.
TEST(ConvoyMetrics, PeaksFromATimeSeeOnlyWhatCameAfterIt) {
  const auto dip = [](int i) { return i >= 20 && i < 25; };
  const auto lag1 = [&](int i) { return dip(i) ? 3.0 : 0.0; };
  const auto e2 = [&](int i) { return i < 10 ? 20.0 : (dip(i) ? -1.5 : 0.0); };
  const std::vector<VehicleTrack> convoy = {
      east_track("lead", 40, [](int i) { return i; }),
      east_track("f1", 40, [&](int i) { return i - 7.0 - lag1(i); }),
      east_track("f2", 40, [&](int i) { return i - 14.0 - lag1(i) - e2(i); })};
  const ConvoyMetrics m = compute_convoy_metrics(convoy, {});

  const WindowPeaks after = range_error_peaks_from(m, 20.0);
  EXPECT_EQ(after.from_s, 20.0);
  ASSERT_EQ(after.max_abs_range_error_m.size(), 2u);
  EXPECT_NEAR(after.max_abs_range_error_m[0], 3.0, 1e-9);
  EXPECT_NEAR(after.max_abs_range_error_m[1], 1.5, 1e-9);
  EXPECT_EQ(after.string_stability_ratio[0], 1.0);
  EXPECT_NEAR(after.string_stability_ratio[1], 0.5, 1e-9);

  const WindowPeaks whole = range_error_peaks_from(m, 0.0);
  EXPECT_NEAR(whole.max_abs_range_error_m[1], 20.0, 1e-9);
  EXPECT_NEAR(whole.string_stability_ratio[1], 20.0 / 3.0, 1e-9);

  // Nothing sampled after the window's start: no peak, nothing amplified.
  const WindowPeaks none = range_error_peaks_from(m, 1000.0);
  EXPECT_EQ(none.max_abs_range_error_m, (std::vector<double>{0.0, 0.0}));
  EXPECT_EQ(none.string_stability_ratio, (std::vector<double>{1.0, 1.0}));
}

TEST(ConvoyMetrics, InRangePartOfTheTime) {
  // Follower 1 lags 6 m over the last quarter, follower 2 lags 5 m over the first half.
  const int n = 20;
  const auto e1 = [](int i) { return i >= 15 ? 6.0 : 0.0; };
  const auto e2 = [](int i) { return i < 10 ? 5.0 : 0.0; };
  const std::vector<VehicleTrack> convoy = {
      east_track("lead", n, [](int i) { return i; }),
      east_track("f1", n, [&](int i) { return i - 7.0 - e1(i); }),
      east_track("f2", n, [&](int i) { return i - 14.0 - e1(i) - e2(i); })};
  const ConvoyMetrics m = compute_convoy_metrics(convoy, {});
  for (int i = 0; i < n; ++i) {
    EXPECT_NEAR(m.series[0][i].range_error_m, e1(i), 1e-12) << i;
    EXPECT_NEAR(m.series[1][i].range_error_m, e2(i), 1e-12) << i;
    EXPECT_EQ(m.all_in_range[i], i >= 10 && i < 15) << i;
  }
  EXPECT_DOUBLE_EQ(m.followers[0].ptic, 0.75);
  EXPECT_DOUBLE_EQ(m.followers[1].ptic, 0.5);
  EXPECT_DOUBLE_EQ(m.all_ptic, 0.25);
}

TEST(ConvoyMetrics, RangeIsMeasuredAlongACurvedTrailNotTheChord) {
  // Leader on a 10 m circle, 0.1 m a sample; the follower 10 m of arc behind (1 rad), where
  // the chord is 20 sin(0.5) = 9.59 m: r_e is 3 m along the arc, 2.59 m by the chord.
  const double radius_m = 10.0;
  const auto on_circle = [radius_m](double theta) {
    // Counter-clockwise: the compass heading is the math angle's tangent.
    return TrackSample{0.0, radius_m * std::cos(theta), radius_m * std::sin(theta),
                       wrap_deg_360(-rad_to_deg(theta)), 1.0};
  };
  const std::vector<VehicleTrack> convoy = {
      make_track("lead", 600, 0.1, [&](int i) { return on_circle(0.01 * i); }),
      make_track("f1", 600, 0.1, [&](int i) { return on_circle(0.01 * i - 1.0); })};
  const ConvoyMetrics m = compute_convoy_metrics(convoy, {});
  for (int i = 150; i < 600; ++i) {
    EXPECT_NEAR(m.series[0][i].range_error_m, 3.0, 1e-3) << i;
    EXPECT_TRUE(m.series[0][i].in_range) << i;
  }
}

TEST(ConvoyMetrics, TwoLapsOfTheCircuitDoNotJumpToTheFirstLap) {
  // The authors' stress circuit run twice at 0.1 m a sample (about 9100 samples x 5 vehicles);
  // each follower exactly 7 m of arc behind its target along the same polygon throughout.
  const std::vector<std::array<double, 2>> circuit = {
      {-68.0, -136.0}, {47.0, -118.0}, {120.0, -47.0}, {93.0, 10.0}};
  double perimeter = 0.0;
  for (std::size_t j = 0; j < circuit.size(); ++j) {
    const auto& a = circuit[j];
    const auto& b = circuit[(j + 1) % circuit.size()];
    perimeter += std::hypot(b[0] - a[0], b[1] - a[1]);
  }
  const int n = static_cast<int>(2.0 * perimeter / 0.1);
  std::vector<VehicleTrack> convoy;
  for (int k = 0; k < 5; ++k) {
    convoy.push_back(make_track(vehicle_name(k), n, 0.1,
                                [&](int i) { return on_polygon(circuit, 0.1 * i - 7.0 * k); }));
  }
  const ConvoyMetrics m = compute_convoy_metrics(convoy, {});
  // The leader's 0.1 m samples cut each corner by a few centimetres of arc; a projection onto
  // lap 1 would be off by a whole lap (about 457 m).
  for (const FollowerMetrics& f : m.followers) {
    EXPECT_LT(f.max_abs_range_error_m, 0.1) << f.name;
    EXPECT_EQ(f.ptic, 1.0) << f.name;
    for (const SeriesPoint& s : m.series[f.k - 1]) ASSERT_LT(s.cross_track_m, 1e-6) << f.name;
  }
  EXPECT_EQ(m.all_ptic, 1.0);
}

TEST(ConvoyMetrics, DrivingBackBesideTheLeadInIsNotReversingAlongIt) {
  // The leader drives a lead-in west along y = 0 from x = 0 to -30, turns through a
  // half-circle of radius 3 m and comes back east along y = -6. Its follower, 7 m of arc
  // behind throughout, cuts over out of the turn to run 1.5 m from the lead-in (4.5 m from
  // the return leg): projected by position alone it would slide back along the lead-in and
  // lag by more each sample.
  const double kPi = std::acos(-1.0);
  const double r = 3.0;
  const auto leader_at = [&](double s) {
    if (s <= 30.0) return TrackSample{0.0, -s, 0.0, 270.0, 1.0};  // s < 0: east of the start
    const double arc = s - 30.0;
    if (arc <= r * kPi) {
      const double a = arc / r;  // turning left, from west through south to east
      return TrackSample{0.0, -30.0 - r * std::sin(a), -r + r * std::cos(a),
                         270.0 - a * 180.0 / kPi, 1.0};
    }
    return TrackSample{0.0, -30.0 + (arc - r * kPi), -2.0 * r, 90.0, 1.0};
  };
  const int n = 800;  // 80 m at 0.1 m a sample
  const VehicleTrack leader = make_track("lead", n, 0.1, [&](int i) { return leader_at(0.1 * i); });
  const VehicleTrack follower = make_track("f1", n, 0.1, [&](int i) {
    TrackSample p = leader_at(0.1 * i - 7.0);
    if (p.heading_deg == 90.0) {
      p.y_m = std::min(-1.5, p.y_m + (p.x_m + 30.0));  // north-east, then beside the lead-in
      if (p.y_m < -1.5) p.heading_deg = 45.0;
    }
    return p;
  });
  const ConvoyMetrics m = compute_convoy_metrics({leader, follower}, {});
  // It keeps its arc on the return leg: off by no more than the cut's few metres.
  EXPECT_LT(m.followers[0].max_abs_range_error_m, 4.0);
  EXPECT_EQ(m.followers[0].ptic, 1.0);
  // Without the heading gate the projection slides back along the lead-in.
  MetricsParams ungated;
  ungated.heading_gate_speed_mps = 1e9;
  EXPECT_GT(compute_convoy_metrics({leader, follower}, ungated).followers[0].max_abs_range_error_m,
            10.0);
}

TEST(ConvoyMetrics, AFollowerThatJoinsFarAlongTheTrailIsReFoundWhereItIs) {
  // The leader drives east along y = 0 for 100 m, north 30 m, then west along y = 30. The
  // follower waits 5 m north of the start until the leader is back at x = 0 on the return
  // leg, then cuts north onto it and drives 7 m of arc behind. Its window, around the start
  // of the lead-in, never reaches the return leg 200 m of arc on.
  const auto leader_at = [](double s) {
    if (s <= 100.0) return TrackSample{0.0, s, 0.0, 90.0, 1.0};
    if (s <= 130.0) return TrackSample{0.0, 100.0, s - 100.0, 0.0, 1.0};
    return TrackSample{0.0, 100.0 - (s - 130.0), 30.0, 270.0, 1.0};
  };
  const int n = 330;
  const VehicleTrack leader = make_track("lead", n, 1.0, [&](int i) { return leader_at(i); });
  const VehicleTrack follower = make_track("f1", n, 1.0, [&](int i) {
    if (i < 230) return TrackSample{0.0, 0.0, 5.0, 0.0, 0.0};
    if (i < 237) return TrackSample{0.0, 0.0, 5.0 + (i - 230) * 25.0 / 7.0, 0.0, 3.6};
    return leader_at(i - 7.0);
  });
  const ConvoyMetrics m = compute_convoy_metrics({leader, follower}, {});
  for (int i = 237; i < n; ++i) {
    ASSERT_NEAR(m.series[0][i].range_error_m, 0.0, 1e-9) << "sample " << i;
    ASSERT_TRUE(m.series[0][i].in_range) << "sample " << i;
  }
  // Within max_cross_track_m of the window's stretch it is not re-found: the same follower
  // 5 m off the lead-in keeps the lead-in's arc while it waits.
  EXPECT_NEAR(m.series[0][100].range_error_m, 100.0 - 7.0, 1e-9);
}

TEST(ConvoyMetrics, FollowerFarOffTheTrailIsNotInRange) {
  // Both sit at the right arc; follower 1 is 20 m abeam of the trail, follower 2 5 m.
  const std::vector<VehicleTrack> convoy = {east_track("lead", 40, [](int i) { return i; }),
                                            east_track(
                                                "f1", 40, [](int i) { return i - 7.0; }, 20.0),
                                            east_track(
                                                "f2", 40, [](int i) { return i - 14.0; }, 5.0)};
  const ConvoyMetrics m = compute_convoy_metrics(convoy, {});
  EXPECT_NEAR(m.followers[0].max_abs_range_error_m, 0.0, 1e-12);
  EXPECT_DOUBLE_EQ(m.series[0][30].cross_track_m, 20.0);
  EXPECT_EQ(m.followers[0].ptic, 0.0);
  EXPECT_EQ(m.followers[1].ptic, 1.0);
  EXPECT_EQ(m.all_ptic, 0.0);
}

TEST(ConvoyMetrics, SpeedErrorUsesTheLeadersSpeedAtTheFollowersArc) {
  // Leader at x = i with speed 0.5 + 0.01 i; follower 7.5 m behind at 0.3 m/s. Behind the
  // leader's start (i < 8) the follower is on the ray, which carries the first speed.
  const int n = 30;
  const std::vector<VehicleTrack> convoy = {
      make_track("lead", n, 1.0,
                 [](int i) {
                   return TrackSample{0.0, 1.0 * i, 0.0, 90.0, 0.5 + 0.01 * i};
                 }),
      make_track("f1", n, 1.0, [](int i) {
        return TrackSample{0.0, i - 7.5, 0.0, 90.0, 0.3};
      })};
  const ConvoyMetrics m = compute_convoy_metrics(convoy, {});
  double sum = 0.0;
  for (int i = 0; i < n; ++i) {
    const double expected = i < 8 ? 0.2 : 0.5 + 0.01 * (i - 7.5) - 0.3;
    EXPECT_NEAR(m.series[0][i].speed_error_mps, expected, 1e-12) << i;
    EXPECT_NEAR(m.series[0][i].range_error_m, 0.5, 1e-12) << i;
    sum += std::abs(expected);
  }
  EXPECT_NEAR(m.followers[0].mean_abs_speed_error_mps, sum / n, 1e-12);
}

TEST(ConvoyMetrics, CollisionsCountOncePerEntry) {
  // Follower 2's distance to follower 1; starting inside counts, 1.0 is not < 1.0.
  const std::vector<double> gap = {0.5, 5.0, 0.5, 0.4, 0.5, 5.0, 0.8, 5.0, 0.99, 1.0, 1.0};
  const int n = static_cast<int>(gap.size());
  const std::vector<VehicleTrack> convoy = {
      make_track("lead", n, 1.0,
                 [](int) {
                   return TrackSample{0.0, 100.0, 100.0, 0.0, 0.0};
                 }),
      make_track("f1", n, 1.0,
                 [](int) {
                   return TrackSample{0.0, 0.0, 0.0, 0.0, 0.0};
                 }),
      make_track("f2", n, 1.0, [&](int i) {
        return TrackSample{0.0, gap[i], 0.0, 0.0, 0.0};
      })};
  const ConvoyMetrics m = compute_convoy_metrics(convoy, {});
  EXPECT_EQ(m.collisions, 4);
  EXPECT_DOUBLE_EQ(m.min_separation_m, 0.4);
  EXPECT_DOUBLE_EQ(m.min_separation_t_s, 3.0);
  EXPECT_EQ(m.closest_a, "f1");
  EXPECT_EQ(m.closest_b, "f2");
  ASSERT_EQ(m.collision_events.size(), 4u);
  const std::vector<std::array<double, 3>> expected = {
      {0.0, 0.0, 0.5}, {2.0, 4.0, 0.4}, {6.0, 6.0, 0.8}, {8.0, 8.0, 0.99}};
  for (std::size_t e = 0; e < expected.size(); ++e) {
    EXPECT_EQ(m.collision_events[e].a, "f1") << e;
    EXPECT_EQ(m.collision_events[e].b, "f2") << e;
    EXPECT_DOUBLE_EQ(m.collision_events[e].start_s, expected[e][0]) << e;
    EXPECT_DOUBLE_EQ(m.collision_events[e].end_s, expected[e][1]) << e;
    EXPECT_DOUBLE_EQ(m.collision_events[e].min_separation_m, expected[e][2]) << e;
  }
}

TEST(MeasureSeparation, CoversAnyTracksInAnyOrder) {
  const int n = 3;
  const std::vector<VehicleTrack> tracks = {
      make_track("a", n, 1.0,
                 [](int) {
                   return TrackSample{0.0, 0.0, 0.0, 0.0, 0.0};
                 }),
      make_track("b", n, 1.0,
                 [](int i) {
                   return TrackSample{0.0, 10.0 - 4.8 * i, 0.0, 0.0, 0.0};
                 }),
      make_track("c", n, 1.0, [](int) {
        return TrackSample{0.0, 50.0, 0.0, 0.0, 0.0};
      })};
  const SeparationSummary s = measure_separation(tracks, 1.0);
  EXPECT_NEAR(s.min_separation_m, 0.4, 1e-12);
  EXPECT_DOUBLE_EQ(s.min_separation_t_s, 2.0);
  EXPECT_EQ(s.closest_a, "a");
  EXPECT_EQ(s.closest_b, "b");
  ASSERT_EQ(s.collisions, 1);
  EXPECT_EQ(s.collision_events[0].a, "a");
  EXPECT_EQ(s.collision_events[0].b, "b");
  EXPECT_DOUBLE_EQ(s.collision_events[0].start_s, 2.0);
  const SeparationSummary reversed = measure_separation({tracks[2], tracks[1], tracks[0]}, 1.0);
  EXPECT_NEAR(reversed.min_separation_m, 0.4, 1e-12);
  EXPECT_EQ(reversed.collisions, 1);
  EXPECT_TRUE(std::isinf(measure_separation({tracks[0]}, 1.0).min_separation_m));
  EXPECT_THROW(measure_separation(tracks, -1.0), ConfigError);
}

TEST(ConvoyMetrics, MinSeparationCoversEveryPairIncludingTheLeader) {
  const std::vector<VehicleTrack> convoy = {
      make_track("lead", 3, 1.0,
                 [](int) {
                   return TrackSample{0.0, 0.0, 0.0, 0.0, 0.0};
                 }),
      make_track("f1", 3, 1.0,
                 [](int) {
                   return TrackSample{0.0, 10.0, 0.0, 0.0, 0.0};
                 }),
      make_track("f2", 3, 1.0, [](int i) {
        return TrackSample{0.0, 0.0, 5.0 - i, 0.0, 0.0};
      })};
  const ConvoyMetrics m = compute_convoy_metrics(convoy, {});
  EXPECT_DOUBLE_EQ(m.min_separation_m, 3.0);  // leader and f2 at the last sample
  EXPECT_EQ(m.collisions, 0);
}

TEST(ConvoyMetrics, RejectsMalformedTracks) {
  const auto line = [](const std::string& name, int n) {
    return east_track(name, n, [](int i) { return i; });
  };
  EXPECT_EQ(error_of({line("abe", 5)}),
            "compute_convoy_metrics: needs a leader and at least one follower, got 1 track(s)");
  EXPECT_EQ(error_of({line("abe", 0), line("ben", 0)}),
            "compute_convoy_metrics: track 'abe' has no samples");
  EXPECT_EQ(error_of({line("abe", 5), line("ben", 4)}),
            "compute_convoy_metrics: track 'ben' has 4 samples, leader 'abe' has 5");

  std::vector<VehicleTrack> tracks = {line("abe", 5), line("ben", 5)};
  tracks[1].samples[2].y_m = NAN;
  EXPECT_EQ(error_of(tracks),
            "compute_convoy_metrics: track 'ben' sample 2: y_m = nan is not finite");
  tracks[1].samples[2].y_m = 0.0;
  tracks[1].samples[3].speed_mps = kInf;
  EXPECT_EQ(error_of(tracks),
            "compute_convoy_metrics: track 'ben' sample 3: speed_mps = inf is not finite");
  tracks[1].samples[3].speed_mps = 1.0;
  tracks[1].samples[4].t_s = 4.5;
  EXPECT_EQ(error_of(tracks),
            "compute_convoy_metrics: track 'ben' sample 4: t_s = 4.5 differs from the leader's 4");
  tracks[1].samples[4].t_s = 4.0;
  tracks[0].samples[1].t_s = 0.0;
  tracks[1].samples[1].t_s = 0.0;
  EXPECT_EQ(error_of(tracks),
            "compute_convoy_metrics: track 'abe' sample 1: t_s = 0 does not increase from 0");
}

TEST(MetricsParams, BadValuesThrowNamingTheKey) {
  const auto msg = [](MetricsParams p) {
    try {
      p.validate();
    } catch (const ConfigError& e) {
      return std::string(e.what());
    }
    return std::string("no throw");
  };
  EXPECT_EQ(msg({}), "no throw");
  EXPECT_EQ(msg({.ideal_range_m = 0.0}), "metrics.ideal_range_m = 0: must be > 0");
  EXPECT_EQ(msg({.in_range_tolerance_m = -1.0}), "metrics.in_range_tolerance_m = -1: must be >= 0");
  EXPECT_EQ(msg({.collision_distance_m = NAN}),
            "metrics.collision_distance_m = nan: must be a finite number");
  EXPECT_EQ(msg({.projection_window_m = 0.0}), "metrics.projection_window_m = 0: must be > 0");
  EXPECT_EQ(msg({.max_cross_track_m = -2.0}), "metrics.max_cross_track_m = -2: must be > 0");

  const std::vector<VehicleTrack> ok = {east_track("a", 3, [](int i) { return i; }),
                                        east_track("b", 3, [](int i) { return i - 7.0; })};
  EXPECT_THROW(compute_convoy_metrics(ok, {.ideal_range_m = -7.0}), ConfigError);
}

}  // namespace
}  // namespace convoy::metrics

namespace convoy::metrics {
namespace {

// Three vehicles 7 m apart on a straight line; "c" sits 7 m behind "a" and "b" 14 m: in the
// tracks' order (a, b, c) b and c are out of range, in the re-formed order (a, c, b) both are in.
std::vector<VehicleTrack> reordered_line(int n) {
  return {east_track("a", n, [](int i) { return i + 0.0; }),
          east_track("b", n, [](int i) { return i - 14.0; }),
          east_track("c", n, [](int i) { return i - 7.0; })};
}

TEST(ConvoyMetricsOrderChanges, PositionsAreMeasuredInTheOrderInForce) {
  const int n = 41;
  const ConvoyMetrics fixed = compute_convoy_metrics(reordered_line(n), {});
  EXPECT_EQ(fixed.all_ptic, 0.0);
  const ConvoyMetrics m = compute_convoy_metrics(reordered_line(n), {}, {{20.0, {0, 2, 1}}});
  for (int i = 0; i < n; ++i) {
    EXPECT_EQ(m.all_in_range[static_cast<std::size_t>(i)], i >= 20) << i;
  }
  EXPECT_NEAR(m.series[0][30].range_error_m, 0.0, 1e-9);  // c behind a
  EXPECT_NEAR(m.series[1][30].range_error_m, 0.0, 1e-9);  // b behind c
  EXPECT_NEAR(m.series[0][10].range_error_m, 7.0, 1e-9);  // before: b behind a, 7 m late
  EXPECT_DOUBLE_EQ(m.all_ptic, 21.0 / 41.0);
}

TEST(ConvoyMetricsOrderChanges, AnUnfilledPositionIsOutOfRangeAndANewLeaderLeadsTheTrail) {
  const int n = 41;
  // From t = 10 only c and b form the convoy (a gone): c leads, b is 7 m behind it.
  const ConvoyMetrics m = compute_convoy_metrics(reordered_line(n), {}, {{10.0, {2, 1}}});
  EXPECT_TRUE(m.series[0][30].in_range);  // b behind c, along c's own trail
  EXPECT_NEAR(m.series[0][30].range_error_m, 0.0, 1e-9);
  EXPECT_FALSE(m.series[1][30].in_range);  // nobody at position 2
  EXPECT_EQ(m.all_ptic, 0.0);
}

TEST(ConvoyMetricsOrderChanges, BadChangesThrow) {
  EXPECT_THROW(compute_convoy_metrics(reordered_line(5), {}, {{1.0, {0, 0}}}),
               std::invalid_argument);
  EXPECT_THROW(compute_convoy_metrics(reordered_line(5), {}, {{1.0, {0, 3}}}),
               std::invalid_argument);
  EXPECT_THROW(compute_convoy_metrics(reordered_line(5), {}, {{2.0, {0, 1, 2}}, {1.0, {0}}}),
               std::invalid_argument);
}

}  // namespace
}  // namespace convoy::metrics
