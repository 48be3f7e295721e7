#include "solver/neighbors/CellGrid.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace sabo::solver {

void CellGrid::build(const std::vector<Vec3>& x, double cellSize) {
    if (!(cellSize > 0.0)) throw std::invalid_argument("CellGrid: cell size must be > 0");
    const std::size_t n = x.size();
    cell_ = cellSize;
    invCell_ = 1.0 / cellSize;
    Vec3 lo = Vec3::Constant(0.0), hi = Vec3::Constant(0.0);
    if (n > 0) {
        lo = hi = x[0];
        for (std::size_t i = 0; i < n; ++i) {  // min/max are exact: order-independent
            if (!x[i].allFinite())
                throw std::runtime_error("CellGrid: particle " + std::to_string(i) +
                                         " has a non-finite position (the run diverged)");
            lo = lo.cwiseMin(x[i]);
            hi = hi.cwiseMax(x[i]);
        }
    }
    origin_ = lo;
    auto cells = [&](double extent) { return static_cast<std::int64_t>(std::floor(extent * invCell_)) + 1; };
    const std::int64_t nx = cells(hi.x() - lo.x()), ny = cells(hi.y() - lo.y()), nz = cells(hi.z() - lo.z());
    if (nx * ny * nz > maxCells || nx * ny * nz <= 0)
        throw std::runtime_error("CellGrid: particles spread over " + std::to_string(nx) + " x " +
                                 std::to_string(ny) + " x " + std::to_string(nz) +
                                 " cells (limit " + std::to_string(maxCells) +
                                 "); particles have escaped the domain");
    nx_ = int(nx), ny_ = int(ny), nz_ = int(nz);
    // A few ulps of the largest cell coordinate, with a wide margin.
    slack_ = 1e-9 * double(1 + std::max({nx, ny, nz}));

    cellOf_.resize(n);
    forEachParticle(n, [&](std::size_t i) {
        const Vec3& p = x[i];
        cellOf_[i] = std::uint32_t((std::int64_t(clampCell(p.z() - lo.z(), nz_)) * ny_ +
                                    clampCell(p.y() - lo.y(), ny_)) * nx_ + clampCell(p.x() - lo.x(), nx_));
    });
    // Stable counting sort (serial, O(n + cells)).
    cellStart_.assign(std::size_t(cellCount()) + 1, 0);
    for (std::size_t i = 0; i < n; ++i) ++cellStart_[cellOf_[i] + 1];
    for (std::size_t c = 1; c < cellStart_.size(); ++c) cellStart_[c] += cellStart_[c - 1];
    order_.resize(n);
    // Scatter using cellStart_ as running cursors, then shift back.
    for (std::size_t i = 0; i < n; ++i) order_[cellStart_[cellOf_[i]]++] = std::uint32_t(i);
    for (std::size_t c = cellStart_.size() - 1; c > 0; --c) cellStart_[c] = cellStart_[c - 1];
    cellStart_[0] = 0;
    sorted_.resize(3 * n);
    forEachParticle(n, [&](std::size_t k) {
        for (int a = 0; a < 3; ++a) sorted_[3 * k + a] = x[order_[k]][a];
    });
}

}  // namespace sabo::solver
