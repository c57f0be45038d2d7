#pragma once
// The helm's decision domain (paper Eq. 1, convoy-facts section 8): course 0..359 deg in 1 deg
// steps x speed 0..2.0 m/s in 0.1 m/s steps, and a utility grid over it.

#include <array>
#include <cstddef>
#include <vector>

namespace convoy::helm {

inline constexpr int kCourseCount = 360;
inline constexpr int kSpeedCount = 21;
inline constexpr double kSpeedStepMps = 0.1;
inline constexpr double kMaxSpeedMps = 2.0;
inline constexpr std::size_t kCellCount = kCourseCount * kSpeedCount;

constexpr double course_of(int course_index) {
  return static_cast<double>(course_index);
}
constexpr double speed_of(int speed_index) {
  return kSpeedStepMps * speed_index;
}
/// Nearest speed index for a speed (clamped to the domain).
int speed_index_of(double speed_mps);
/// Nearest course index for a compass course (wrapped).
int course_index_of(double course_deg);

/// The speed between grid steps that the utility around the best cell points at: the vertex of
/// the tent (two lines of equal and opposite slope) through the best cell's utility `at` and its
/// speed neighbours' on the same course, `below` and `above`, at most half a step off. A 0.1 m/s
/// grid alone rounds a wanted 1.243 m/s to 1.2, and a convoy law asking for a few cm/s more
/// than its target gets nothing (ConvoyBaseline sat 12 m behind its target that way). Keeps the
/// grid speed at either end of the domain, when `at` is not strictly above `below`, and when
/// `above` equals `at` (a plateau: the lowest of equals, as the helm's tie-break).
double refined_speed_mps(int speed_index, float below, float at, float above);

/// Utility over the domain, values nominally in [0, 100]; cell (course c, speed s) at
/// s * kCourseCount + c, so that one speed row is contiguous.
class UtilityGrid {
 public:
  UtilityGrid() : cells_(kCellCount, 0.0f) {}

  float& at(int course_index, int speed_index) {
    return cells_[static_cast<std::size_t>(speed_index * kCourseCount + course_index)];
  }
  float at(int course_index, int speed_index) const {
    return cells_[static_cast<std::size_t>(speed_index * kCourseCount + course_index)];
  }
  float* data() { return cells_.data(); }
  const float* data() const { return cells_.data(); }
  void fill(float value);

  /// The usual IvP objective: w_course * course_utility(c) + w_speed * speed_utility(s), both
  /// given in [0, 100]; weights are normalised to sum to 1.
  void set_coupled(const std::array<float, kCourseCount>& course_utility,
                   const std::array<float, kSpeedCount>& speed_utility, double course_weight,
                   double speed_weight);

 private:
  std::vector<float> cells_;
};

/// A peak (after IvP's ZAIC_PEAK): 100 at the centre, falling linearly by summit_delta over
/// peak_width, then linearly to 0 over a further base_width. With summit_delta > 0 the utility
/// is strictly highest at the centre, so the helm's argmax lands on it.
struct Peak {
  double centre = 0.0;
  double peak_width = 0.0;    ///< distance over which utility drops by summit_delta
  double base_width = 1.0;    ///< further distance over which it drops to 0
  double summit_delta = 0.0;  ///< utility lost across the peak width, in [0, 100]
};

/// Course utility for a peak on the circle (distances wrap at 360).
std::array<float, kCourseCount> course_peak(const Peak& peak);
/// Speed utility for a peak on the speed axis.
std::array<float, kSpeedCount> speed_peak(const Peak& peak);

}  // namespace convoy::helm
