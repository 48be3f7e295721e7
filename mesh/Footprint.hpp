#pragma once
// Plan-view footprints of structures, in plain 2D geometry.
#include "terrain/Geometry.hpp"

#include <string>
#include <vector>

namespace sabo::mesh {

// The crest line buffered by thickness/2 on each side, with flat (square-cut)
// ends and mitred joints, counter-clockwise. For a simple result its area is
// exactly polylineLength(crestLine) * thickness (each segment contributes a
// trapezoid whose mid-line is the segment). Repeated points are ignored.
// Throws std::invalid_argument with the reason when the line has fewer than two
// distinct points, thickness <= 0, a joint turns by more than 120 degrees, or
// the buffered outline crosses itself (segments short for the thickness).
Ring wallFootprint(const std::vector<Vec2>& crestLine, double thickness);

// True if no two non-adjacent edges of the ring touch or cross and no two
// adjacent edges overlap.
bool ringIsSimple(const Ring& ring);

// Removes repeated consecutive vertices (and a repeated closing vertex).
Ring dropRepeatedVertices(const Ring& ring, double tolerance);

}  // namespace sabo::mesh
