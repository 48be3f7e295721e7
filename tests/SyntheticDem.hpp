#pragma once
// DEMs of known shape for tests: a grid with its values set from a function of the
// cell centres.
#include "terrain/Heightfield.hpp"

#include <functional>

namespace sabo::test {

// n x n cells of `cell` metres with the north-west corner at (xmin, ymax), every cell
// valid with z(centre x, centre y).
inline Heightfield functionDem(double xmin, double ymax, double cell, int n, const std::function<double(double, double)>& z,
                               Crs crs = {}) {
    GridSpec g;
    g.xmin = xmin;
    g.ymax = ymax;
    g.cell = cell;
    g.nx = g.ny = n;
    Heightfield dem(g, std::move(crs));
    for (int j = 0; j < g.ny; ++j)
        for (int i = 0; i < g.nx; ++i) dem.at(i, j) = static_cast<float>(z(g.centreX(i), g.centreY(j)));
    return dem;
}

}  // namespace sabo::test
