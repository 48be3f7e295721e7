#include "mesh/DemSurface.hpp"

#include <algorithm>
#include <cmath>

namespace sabo::mesh {

std::optional<double> groundElevation(const Heightfield& dem, Vec2 p) { return dem.ground(p.x, p.y); }

bool inValidCell(const Heightfield& dem, Vec2 p) {
    const GridSpec& g = dem.grid();
    const double u = (p.x - g.xmin) / g.cell, v = (g.ymax - p.y) / g.cell;
    const double eps = 1e-9;
    if (u < -eps || v < -eps || u > g.nx + eps || v > g.ny + eps) return false;
    // Every cell whose closed square contains p (up to four at a corner).
    const int ia = std::max(0, static_cast<int>(std::floor(u - eps)));
    const int ib = std::min(g.nx - 1, static_cast<int>(std::floor(u + eps)));
    const int ja = std::max(0, static_cast<int>(std::floor(v - eps)));
    const int jb = std::min(g.ny - 1, static_cast<int>(std::floor(v + eps)));
    for (int j = ja; j <= jb; ++j)
        for (int i = ia; i <= ib; ++i)
            if (dem.valid(i, j)) return true;
    return false;
}

}  // namespace sabo::mesh
