#include "mesh/DemSurface.hpp"

#include <algorithm>
#include <cmath>

namespace sabo::mesh {

std::optional<double> groundElevation(const Heightfield& dem, Vec2 p) {
    const GridSpec& g = dem.grid();
    const double eps = 1e-9 * g.cell;
    if (g.nx < 1 || g.ny < 1 || p.x < g.xmin - eps || p.x > g.xmax() + eps || p.y < g.ymin() - eps ||
        p.y > g.ymax + eps)
        return std::nullopt;
    // Continuous centre coordinates (centres at integers), clamped to the centre box.
    const double u = std::clamp((p.x - g.xmin) / g.cell - 0.5, 0.0, g.nx - 1.0);
    const double v = std::clamp((g.ymax - p.y) / g.cell - 0.5, 0.0, g.ny - 1.0);
    const int i0 = std::clamp(static_cast<int>(std::floor(u)), 0, std::max(0, g.nx - 2));
    const int j0 = std::clamp(static_cast<int>(std::floor(v)), 0, std::max(0, g.ny - 2));
    const int i1 = std::min(i0 + 1, g.nx - 1), j1 = std::min(j0 + 1, g.ny - 1);
    const double fu = std::clamp(u - i0, 0.0, 1.0), fv = std::clamp(v - j0, 0.0, 1.0);
    const int is[4] = {i0, i1, i0, i1}, js[4] = {j0, j0, j1, j1};
    const double w[4] = {(1 - fu) * (1 - fv), fu * (1 - fv), (1 - fu) * fv, fu * fv};
    double sw = 0, swz = 0;
    for (int c = 0; c < 4; ++c) {
        const float z = dem.at(is[c], js[c]);
        if (w[c] <= 0 || std::isnan(z)) continue;
        sw += w[c];
        swz += w[c] * z;
    }
    // A nodata centre at the same index as a valid one (nx or ny == 1) counts once
    // per occurrence in both sums, so the ratio is unaffected.
    if (sw <= 1e-12) return std::nullopt;
    return swz / sw;
}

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
