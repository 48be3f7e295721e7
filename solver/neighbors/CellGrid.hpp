#pragma once
// Uniform cell grid for fixed-radius neighbour search (the cells within ceil(radius/edge)
// of a particle's cell hold all its neighbours). Particles are counting-sorted by
// cell (stable: ties keep index order), so neighbour iteration order depends only on the
// positions, never on the thread count -- the root of bit-identical runs.
// Cells are numbered x-fastest; the cells of one x-row are contiguous in order(), so a
// neighbour query walks one contiguous range per (y, z) row. No physics here.
#include <cmath>
#include <cstdint>
#include <vector>

#include "solver/core/Vec3.hpp"

namespace sabo::solver {

class CellGrid {
public:
    // Rebuilds the grid for positions x with cell edge `cellSize` > 0. Reuses its buffers
    // (no allocation once they have grown). Throws std::runtime_error on a non-finite
    // position or a grid above maxCells.
    void build(const std::vector<Vec3>& x, double cellSize);

    // Particle indices sorted by cell (stable).
    const std::vector<std::uint32_t>& order() const { return order_; }
    double cellSize() const { return cell_; }
    std::int64_t cellCount() const { return std::int64_t(nx_) * ny_ * nz_; }

    // Calls f(j, xij, r2) for every particle j (including i itself) with
    // r2 = |x_i - x_j|^2 < radius^2, xij = x_i - x_j. Any radius: the search reaches
    // ceil(radius / cellSize()) cells each way (cells of radius/2 visit 42% fewer candidates
    // than cells of radius).
    template <class F>
    void forEachNeighbor(const std::vector<Vec3>& x, std::size_t i, double radius, F&& f) const {
        forEachNear(x, x[i], radius, f);
    }

    // Same, around an arbitrary point p (xij = p - x_j).
    template <class F>
    void forEachNear(const std::vector<Vec3>& x, const Vec3& p, double radius, F&& f) const {
        const double r2max = radius * radius;
        const int cx = clampCell(p.x() - origin_.x(), nx_), cy = clampCell(p.y() - origin_.y(), ny_),
                  cz = clampCell(p.z() - origin_.z(), nz_);
        const int reach = static_cast<int>(std::ceil(radius * invCell_ - 1e-9));
        const int x0 = cx > reach ? cx - reach : 0, x1 = cx + reach < nx_ ? cx + reach : nx_ - 1;
        for (int kz = (cz > reach ? cz - reach : 0); kz <= cz + reach && kz < nz_; ++kz) {
            for (int ky = (cy > reach ? cy - reach : 0); ky <= cy + reach && ky < ny_; ++ky) {
                const std::int64_t row = (std::int64_t(kz) * ny_ + ky) * nx_;
                const std::uint32_t b = cellStart_[row + x0], e = cellStart_[row + x1 + 1];
                for (std::uint32_t k = b; k < e; ++k) {
                    const std::uint32_t j = order_[k];
                    const Vec3 d = p - x[j];
                    const double r2 = d.squaredNorm();
                    if (r2 < r2max) f(j, d, r2);
                }
            }
        }
    }

    static constexpr std::int64_t maxCells = 64'000'000;

private:
    int clampCell(double offset, int n) const {
        const int c = static_cast<int>(std::floor(offset * invCell_));
        return c < 0 ? 0 : (c >= n ? n - 1 : c);
    }

    Vec3 origin_ = Vec3::Zero();
    double cell_ = 1.0, invCell_ = 1.0;
    int nx_ = 1, ny_ = 1, nz_ = 1;
    std::vector<std::uint32_t> cellStart_;  // size cellCount()+1, offsets into order_
    std::vector<std::uint32_t> order_;
    std::vector<std::uint32_t> cellOf_;     // scratch: cell of each particle
};

// Runs f(i) for every particle index in [0, n), OpenMP-parallel (static schedule).
// Gather-style pair loops put the neighbour walk inside f, each i writing only its own
// outputs, so results do not depend on the thread count.
// Below parallelMinParticles the loop runs on the calling thread: a parallel region costs
// a barrier, and on a loaded machine a barrier waits for a descheduled thread (ms), which
// made an 800-particle test take minutes. Results are identical either way.
constexpr std::int64_t parallelMinParticles = 4096;

// Chunks are handed out dynamically: on a shared machine a static split waits for the
// thread whose core is busy (2 threads ran slower than 1). Each i is computed the same
// way whichever thread takes it, so results stay independent of the schedule.
template <class F>
void forEachParticle(std::size_t n, F&& f) {
    const auto count = static_cast<std::int64_t>(n);
#pragma omp parallel for schedule(dynamic, 512) if (count >= parallelMinParticles)
    for (std::int64_t i = 0; i < count; ++i) f(static_cast<std::size_t>(i));
}

}  // namespace sabo::solver
