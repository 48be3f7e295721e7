#pragma once
// The outline of a DEM's valid area (the union of its valid cells) as
// polygons for meshing.
//
// The exact outline runs along cell edges in unit steps, which would force
// cell-sized boundary elements along every staircase and pinch where valid cells
// touch only at a corner. Instead each ring joins the midpoints of its unit cell
// edges ("corner cutting"): a straight run keeps its line, a 45-degree staircase
// becomes one straight line, and each corner loses (convex) or gains (concave)
// a triangle of 1/8 cell^2. Since convex minus concave corners is 4 for an outer
// ring and -4 for a hole, the enclosed area equals the valid area up to
// 0.5 cell^2 per ring (less for outer rings, more for holes). Corner-touching
// cells are kept apart (4-connectivity), so rings never touch each other.
// Every outline point is within 0.5 cell of a valid cell.
#include "terrain/Geometry.hpp"
#include "terrain/Heightfield.hpp"

#include <vector>

namespace sabo::mesh {

struct OutlinePolygon {
    Ring outer;               // counter-clockwise
    std::vector<Ring> holes;  // clockwise
};

// Polygons (outer ring + holes) covering the valid cells, collinear points merged.
std::vector<OutlinePolygon> validOutline(const Heightfield& dem);

}  // namespace sabo::mesh
