#pragma once
// The ground surface that meshes are fitted to, defined over the whole union
// of valid DEM cells. Heightfield::sample interpolates bilinearly between cell
// centres, so it is undefined in the outer half-cell band of the valid area
// (around nodata and at the grid edge), where meshes still need vertices.
#include "terrain/Geometry.hpp"
#include "terrain/Heightfield.hpp"

#include <optional>

namespace sabo::mesh {

// Normalised bilinear elevation (Heightfield::ground): the bilinear interpolation
// of the four cell centres around p (p clamped into the centre-to-centre box of
// the grid), with the weights of nodata centres dropped and the rest renormalised.
//  - equals dem.sample(p) wherever that is defined;
//  - is continuous, and defined everywhere in the union of valid cells (the
//    cell containing p is valid and carries weight >= 1/4);
//  - at the grid edge it extends the edge values outwards at constant slope 0.
// nullopt outside the grid or where all four centres with weight > 0 are nodata.
std::optional<double> groundElevation(const Heightfield& dem, Vec2 p);

// True if p lies in a valid cell (cells are closed squares, so a point on an
// edge or corner shared with a valid cell counts). False outside the grid.
bool inValidCell(const Heightfield& dem, Vec2 p);

}  // namespace sabo::mesh
