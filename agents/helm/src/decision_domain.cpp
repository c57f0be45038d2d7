#include "convoy/helm/decision_domain.h"

#include <algorithm>
#include <cmath>

#include "convoy/common/angles.h"

namespace convoy::helm {

int speed_index_of(double speed_mps) {
  if (!std::isfinite(speed_mps)) return 0;
  const long i = std::lround(speed_mps / kSpeedStepMps);
  return static_cast<int>(std::clamp(i, 0L, static_cast<long>(kSpeedCount - 1)));
}

int course_index_of(double course_deg) {
  if (!std::isfinite(course_deg)) return 0;
  const long i = std::lround(wrap_deg_360(course_deg));
  return static_cast<int>(i % kCourseCount);
}

double refined_speed_mps(int speed_index, float below, float at, float above) {
  const double grid_mps = speed_of(speed_index);
  if (speed_index <= 0 || speed_index >= kSpeedCount - 1) return grid_mps;
  if (!(at > below) || !(at > above)) return grid_mps;  // also a non-finite utility
  const double drop = static_cast<double>(at) - std::min(below, above);
  const double offset = (static_cast<double>(above) - below) / (2.0 * drop);
  return grid_mps + std::clamp(offset, -0.5, 0.5) * kSpeedStepMps;
}

void UtilityGrid::fill(float value) {
  std::fill(cells_.begin(), cells_.end(), value);
}

void UtilityGrid::set_coupled(const std::array<float, kCourseCount>& course_utility,
                              const std::array<float, kSpeedCount>& speed_utility,
                              double course_weight, double speed_weight) {
  const double sum = course_weight + speed_weight;
  const float wc = static_cast<float>(sum > 0.0 ? course_weight / sum : 0.5);
  const float ws = static_cast<float>(sum > 0.0 ? speed_weight / sum : 0.5);
  for (int s = 0; s < kSpeedCount; ++s) {
    const float speed_term = ws * speed_utility[static_cast<std::size_t>(s)];
    float* row = cells_.data() + s * kCourseCount;
    for (int c = 0; c < kCourseCount; ++c) {
      row[c] = wc * course_utility[static_cast<std::size_t>(c)] + speed_term;
    }
  }
}

namespace {

float peak_value(double distance, const Peak& peak) {
  const double d = std::abs(distance);
  if (d <= peak.peak_width) {
    const double drop = peak.peak_width > 0.0 ? peak.summit_delta * d / peak.peak_width : 0.0;
    return static_cast<float>(100.0 - drop);
  }
  const double top = 100.0 - peak.summit_delta;
  const double beyond = d - peak.peak_width;
  if (beyond >= peak.base_width) return 0.0f;
  return static_cast<float>(top * (1.0 - beyond / peak.base_width));
}

}  // namespace

std::array<float, kCourseCount> course_peak(const Peak& peak) {
  std::array<float, kCourseCount> out{};
  // The centre wrapped once to [0, 360) keeps every difference within (-360, 360), so one
  // conditional fold replaces a per-course fmod (this runs for every behaviour every tick).
  const double centre = wrap_deg_360(peak.centre);
  for (int c = 0; c < kCourseCount; ++c) {
    double d = course_of(c) - centre;
    if (d > 180.0) d -= 360.0;
    if (d <= -180.0) d += 360.0;
    out[static_cast<std::size_t>(c)] = peak_value(d, peak);
  }
  return out;
}

std::array<float, kSpeedCount> speed_peak(const Peak& peak) {
  std::array<float, kSpeedCount> out{};
  for (int s = 0; s < kSpeedCount; ++s) {
    out[static_cast<std::size_t>(s)] = peak_value(speed_of(s) - peak.centre, peak);
  }
  return out;
}

}  // namespace convoy::helm
