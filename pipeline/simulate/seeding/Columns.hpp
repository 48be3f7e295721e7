#pragma once
// Vertical columns of a square lattice over a polygon on the terrain: the shared
// geometry of source and sediment seeding.
#include "terrain/Geometry.hpp"
#include "terrain/Heightfield.hpp"

#include <vector>

namespace sabo::seeding {

struct Column {
    double x, y;     // lattice site (m), cell centres of a grid of `spacing` aligned to multiples of it
    double ground;   // m, Heightfield::ground at (x, y)
    double slope;    // |grad z| of the ground there (finite differences over `spacing`)
    double firstZ;   // m, centre of the lowest sphere of radius `clearance`: ground + clearance
                     // along the normal, i.e. ground + clearance * sqrt(1 + slope^2)
};

// Sites inside the polygon (even-odd over its rings) where the ground is defined, in
// row-major order (north to south, west to east): deterministic.
std::vector<Column> latticeColumns(const Heightfield& dem, const std::vector<Ring>& polygon, double spacing,
                                   double clearance);

}  // namespace sabo::seeding
