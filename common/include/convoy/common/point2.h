#pragma once
// A point in the world frame (x east, y north), metres.

namespace convoy {

struct Point2 {
  double x_m = 0.0;
  double y_m = 0.0;
  bool operator==(const Point2&) const = default;
};

}  // namespace convoy
