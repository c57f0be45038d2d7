#pragma once
// Plane polygons (x east, y north, metres): the operating region's geometry, shared by its
// validation (at mission load) and the behaviour that enforces it.

#include <string>
#include <vector>

#include "convoy/common/point2.h"

namespace convoy {

/// Twice the signed area (shoelace): > 0 for counter-clockwise in x-east / y-north.
double twice_signed_area(const std::vector<Point2>& polygon);

/// Throws convoy::ConfigError naming `key` (or "key[i]" for the vertex at fault) unless the
/// polygon encloses an area, turns the same way at every vertex and winds exactly once.
void require_convex(const std::vector<Point2>& polygon, const std::string& key);

}  // namespace convoy
