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
        forEachCandidateRange(p, radius, [&](std::uint32_t b, std::uint32_t e) {
            for (std::uint32_t k = b; k < e; ++k) {
                const std::uint32_t j = order_[k];
                const Vec3 d = p - x[j];
                const double r2 = d.squaredNorm();
                if (r2 < r2max) f(j, d, r2);
            }
        });
    }

    // f(b, e) for ranges [b, e) of order() (for collectWithin) that together hold
    // every particle within `radius` of p, plus some beyond it (the caller tests r).
    // Each (y, z) row of cells is cut to the x-range the sphere covers at the row's
    // nearest y-z distance, and rows beyond the radius are skipped: for cells of half
    // the radius this visits ~40% fewer candidates than the full 5 x 5 x 5 block.
    // Distances are taken in cell units with the same expression that binned the
    // particles (clampCell), plus a slack above its rounding error (slack_), so rounding
    // never drops a neighbour.
    template <class F>
    void forEachCandidateRange(const Vec3& p, double radius, F&& f) const {
        const double tx = (p.x() - origin_.x()) * invCell_, ty = (p.y() - origin_.y()) * invCell_,
                     tz = (p.z() - origin_.z()) * invCell_;
        const double rc = radius * invCell_, rc2 = rc * rc, slack = slack_;
        const int cy = clampCell(p.y() - origin_.y(), ny_), cz = clampCell(p.z() - origin_.z(), nz_);
        const int reach = static_cast<int>(std::ceil(rc - 1e-9));
        // Gap between coordinate t and cell k's slab [k, k+1), in cell units (0 inside).
        auto gap = [slack](double t, int k) {
            const double g = t < k ? k - t : (t > k + 1 ? t - (k + 1) : 0.0);
            return g > slack ? g - slack : 0.0;
        };
        for (int kz = (cz > reach ? cz - reach : 0); kz <= cz + reach && kz < nz_; ++kz) {
            const double gz = gap(tz, kz), gz2 = gz * gz;
            if (gz2 >= rc2) continue;
            for (int ky = (cy > reach ? cy - reach : 0); ky <= cy + reach && ky < ny_; ++ky) {
                const double gy = gap(ty, ky), rest = rc2 - gz2 - gy * gy;
                if (rest <= 0.0) continue;
                const double w = std::sqrt(rest) + slack;
                const int x0 = clampIndex(std::floor(tx - w), nx_), x1 = clampIndex(std::floor(tx + w), nx_);
                const std::int64_t row = (std::int64_t(kz) * ny_ + ky) * nx_;
                const std::uint32_t b = cellStart_[row + x0], e = cellStart_[row + x1 + 1];
                if (b < e) f(b, e);
            }
        }
    }

    // Writes the particles k in [b, e) of order() within sqrt(r2max) of p to list[c], list[c+1],
    // ... (never past list[last]) and returns the new count, which exceeds last + 1 when
    // the list overflowed. Reads the positions of the last build from a cell-sorted copy
    // (contiguous, 8 candidates per step with AVX-512, branch-free otherwise).
    // r^2 = fma(dx, dx, fma(dy, dy, dz dz)) on every path, so j lists i iff i lists j.
    std::uint32_t collectWithin(const Vec3& p, double r2max, std::uint32_t b, std::uint32_t e, std::uint32_t* list,
                                std::uint32_t c, std::uint32_t last) const;

    static constexpr std::int64_t maxCells = 64'000'000;

private:
    int clampCell(double offset, int n) const { return clampIndex(std::floor(offset * invCell_), n); }
    static int clampIndex(double c, int n) {  // c integral; clamped in double (no int overflow)
        return c < 0.0 ? 0 : (c >= n ? n - 1 : static_cast<int>(c));
    }

    Vec3 origin_ = Vec3::Zero();
    double cell_ = 1.0, invCell_ = 1.0;
    double slack_ = 1e-9;  // cell units; > the rounding of (x - origin) / cell over the grid
    int nx_ = 1, ny_ = 1, nz_ = 1;
    std::vector<std::uint32_t> cellStart_;  // size cellCount()+1, offsets into order_
    std::vector<std::uint32_t> order_;
    std::vector<std::uint32_t> cellOf_;     // scratch: cell of each particle
    std::vector<double> sortedX_, sortedY_, sortedZ_;  // x[order_[k]] by component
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
