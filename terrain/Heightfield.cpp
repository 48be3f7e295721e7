#include "terrain/Heightfield.hpp"

#include <algorithm>
#include <limits>

namespace sabo {

GridSpec GridSpec::covering(const BoundingBox& box, double cell) {
    GridSpec g;
    g.cell = cell;
    g.xmin = std::floor(box.xmin / cell) * cell;
    g.ymax = std::ceil(box.ymax / cell) * cell;
    g.nx = std::max(1, static_cast<int>(std::ceil((box.xmax - g.xmin) / cell - 1e-9)));
    g.ny = std::max(1, static_cast<int>(std::ceil((g.ymax - box.ymin) / cell - 1e-9)));
    return g;
}

Heightfield::Heightfield(const GridSpec& grid, Crs crs)
    : grid_(grid), crs_(std::move(crs)),
      z_(static_cast<std::size_t>(grid.nx) * grid.ny, std::numeric_limits<float>::quiet_NaN()) {}

GridSpec::Stencil GridSpec::bilinear(double x, double y) const {
    // Continuous centre coordinates (centres at integers), clamped to the centre box.
    const double u = std::clamp((x - xmin) / cell - 0.5, 0.0, std::max(0, nx - 1) * 1.0);
    const double v = std::clamp((ymax - y) / cell - 0.5, 0.0, std::max(0, ny - 1) * 1.0);
    const int i0 = std::clamp(static_cast<int>(std::floor(u)), 0, std::max(0, nx - 2));
    const int j0 = std::clamp(static_cast<int>(std::floor(v)), 0, std::max(0, ny - 2));
    const int i1 = std::min(i0 + 1, nx - 1), j1 = std::min(j0 + 1, ny - 1);
    const double fu = std::clamp(u - i0, 0.0, 1.0), fv = std::clamp(v - j0, 0.0, 1.0);
    return {{i0, i1, i0, i1}, {j0, j0, j1, j1}, {(1 - fu) * (1 - fv), fu * (1 - fv), (1 - fu) * fv, fu * fv}};
}

bool GridSpec::contains(double x, double y) const {
    const double eps = 1e-9 * cell;
    return nx > 0 && ny > 0 && x >= xmin - eps && x <= xmax() + eps && y >= ymin() - eps && y <= ymax + eps;
}

std::optional<double> Heightfield::sample(double x, double y) const {
    // Only between cell centres, and only where all four are valid.
    const double u = (x - grid_.xmin) / grid_.cell - 0.5;
    const double v = (grid_.ymax - y) / grid_.cell - 0.5;
    if (u < -1e-9 || v < -1e-9 || u > grid_.nx - 1 + 1e-9 || v > grid_.ny - 1 + 1e-9) return std::nullopt;
    const GridSpec::Stencil st = grid_.bilinear(x, y);
    double z = 0;
    for (int c = 0; c < 4; ++c) {
        const float zc = at(st.i[c], st.j[c]);
        if (std::isnan(zc)) return std::nullopt;
        z += st.w[c] * zc;
    }
    return z;
}

std::optional<double> Heightfield::ground(double x, double y) const {
    if (!grid_.contains(x, y)) return std::nullopt;
    const GridSpec::Stencil st = grid_.bilinear(x, y);
    double sw = 0, swz = 0;
    for (int c = 0; c < 4; ++c) {
        const float z = at(st.i[c], st.j[c]);
        if (st.w[c] <= 0 || std::isnan(z)) continue;
        sw += st.w[c];
        swz += st.w[c] * z;
    }
    // A nodata centre at the same index as a valid one (nx or ny == 1) counts once
    // per occurrence in both sums, so the ratio is unaffected.
    if (sw <= 1e-12) return std::nullopt;
    return swz / sw;
}

bool Heightfield::inValidCell(double x, double y) const {
    const GridSpec& g = grid_;
    const Vec2 p{x, y};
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
            if (valid(i, j)) return true;
    return false;
}

std::optional<Vec2> Heightfield::gradient(int i, int j) const {
    if (!valid(i, j)) return std::nullopt;
    auto diff = [&](int ia, int ja, int ib, int jb, double& out) {
        // Central difference where both sides exist, one-sided otherwise.
        const bool a = ia >= 0 && ja >= 0 && ia < nx() && ja < ny() && valid(ia, ja);
        const bool b = ib >= 0 && jb >= 0 && ib < nx() && jb < ny() && valid(ib, jb);
        if (a && b) out = (at(ib, jb) - at(ia, ja)) / (2 * cell());
        else if (b) out = (at(ib, jb) - at(i, j)) / cell();
        else if (a) out = (at(i, j) - at(ia, ja)) / cell();
        else return false;
        return true;
    };
    Vec2 g;
    double dzdrow = 0;
    if (!diff(i - 1, j, i + 1, j, g.x) || !diff(i, j - 1, i, j + 1, dzdrow)) return std::nullopt;
    g.y = -dzdrow;  // rows run southwards
    return g;
}

std::size_t Heightfield::validCount() const {
    return static_cast<std::size_t>(
        std::count_if(z_.begin(), z_.end(), [](float v) { return !std::isnan(v); }));
}

std::optional<std::pair<double, double>> Heightfield::range() const {
    double lo = INFINITY, hi = -INFINITY;
    for (float v : z_)
        if (!std::isnan(v)) {
            lo = std::min<double>(lo, v);
            hi = std::max<double>(hi, v);
        }
    if (lo > hi) return std::nullopt;
    return std::make_pair(lo, hi);
}

std::array<double, 6> Heightfield::geoTransform() const {
    return {grid_.xmin, grid_.cell, 0.0, grid_.ymax, 0.0, -grid_.cell};
}

}  // namespace sabo
