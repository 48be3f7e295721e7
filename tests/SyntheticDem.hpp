#pragma once
// Grids and DEMs of known shape for tests.
#include "terrain/Heightfield.hpp"

#include <functional>

namespace sabo::test {

// nx x ny cells of `cell` metres with the north-west corner at (xmin, ymax).
inline GridSpec grid(double xmin, double ymax, double cell, int nx, int ny) {
    GridSpec g;
    g.xmin = xmin;
    g.ymax = ymax;
    g.cell = cell;
    g.nx = nx;
    g.ny = ny;
    return g;
}

// Every cell valid with z(centre x, centre y).
inline Heightfield functionDem(const GridSpec& g, const std::function<double(double, double)>& z, Crs crs = {}) {
    Heightfield dem(g, std::move(crs));
    for (int j = 0; j < g.ny; ++j)
        for (int i = 0; i < g.nx; ++i) dem.at(i, j) = static_cast<float>(z(g.centreX(i), g.centreY(j)));
    return dem;
}

// Square n x n grid.
inline Heightfield functionDem(double xmin, double ymax, double cell, int n, const std::function<double(double, double)>& z,
                               Crs crs = {}) {
    return functionDem(grid(xmin, ymax, cell, n, n), z, std::move(crs));
}

}  // namespace sabo::test
