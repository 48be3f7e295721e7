#pragma once
// Sparse uniform cell grid for fixed-radius neighbour search (the cells within
// ceil(radius/edge) of a particle's cell hold all its neighbours). Particles are sorted by
// cell (stable: ties keep index order), so neighbour iteration order depends only on the
// positions, never on the thread count -- the root of bit-identical runs.
// Cells are numbered x-fastest; the cells of one x-row are contiguous in order(), so a
// neighbour query walks one contiguous range per (y, z) row.
// Only occupied cells and rows are stored: memory and build time are O(n) whatever the
// particles' bounding box (a flow spreading down a valley, a splash far from the rest), so
// there is no cell limit to outgrow. A row is found through a hash of its (y, z) key, its
// x-cells through a dense table over the row's occupied x-span (a binary search over the
// occupied cells for the rare row whose span is mostly empty). No physics here.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include "solver/core/Vec3.hpp"

namespace sabo::solver {

class CellGrid {
public:
    // Rebuilds the grid for positions x with cell edge `cellSize` > 0. Reuses its buffers
    // (no allocation once they have grown). Throws std::runtime_error on a non-finite
    // position or a bounding box beyond 2^62 cells (particles at ~1e6 x the domain size).
    void build(const std::vector<Vec3>& x, double cellSize);

    // Particle indices sorted by cell (stable).
    const std::vector<std::uint32_t>& order() const { return order_; }
    double cellSize() const { return cell_; }
    std::size_t occupiedCells() const { return cellX_.empty() ? 0 : cellX_.size() - 1; }
    std::size_t occupiedRows() const { return rows_.empty() ? 0 : rows_.size() - 1; }
    // Bytes held by the grid's buffers (capacity): O(particles), not O(bounding box).
    std::size_t memoryBytes() const;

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
    // never drops a neighbour. Rows are visited in key order, so after the first row of a
    // z-slab is found by hash, the next ones are the next entries of rows_ (no hashing).
    template <class F>
    void forEachCandidateRange(const Vec3& p, double radius, F&& f) const {
        if (order_.empty()) return;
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
            const std::int64_t slab = std::int64_t(kz) * ny_;
            std::uint32_t next = noRow;  // rows_ index that may hold the next key of this slab
            for (int ky = (cy > reach ? cy - reach : 0); ky <= cy + reach && ky < ny_; ++ky) {
                const double gy = gap(ty, ky), rest = rc2 - gz2 - gy * gy;
                if (rest <= 0.0) continue;
                const std::int64_t key = slab + ky;
                std::uint32_t r;
                if (next == noRow) {
                    r = findRow(key);
                    if (r == noRow) continue;
                } else {
                    while (rows_[next].key < key) ++next;  // the sentinel row stops it
                    if (rows_[next].key != key) continue;
                    r = next;
                }
                next = r + 1;
                const Row& row = rows_[r];
                // Cut to the row's occupied x-span in double (no int overflow far away).
                const double w = std::sqrt(rest) + slack;
                const double f0 = std::max(std::floor(tx - w), double(row.xmin));
                const double f1 = std::min(std::floor(tx + w), double(row.xmax));
                if (f0 > f1) continue;
                const int x0 = int(f0), x1 = int(f1);
                std::uint32_t b, e;
                if (row.span != noSpan) {
                    b = spanStart_[row.span + std::uint32_t(x0 - row.xmin)];
                    e = spanStart_[row.span + std::uint32_t(x1 + 1 - row.xmin)];
                } else {
                    const std::int32_t *first = cellX_.data() + row.cell, *last = cellX_.data() + rows_[r + 1].cell;
                    const std::int32_t* lo = std::lower_bound(first, last, x0);
                    b = cellStart_[std::size_t(lo - cellX_.data())];
                    e = cellStart_[std::size_t(std::upper_bound(lo, last, x1) - cellX_.data())];
                }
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

    // Both at once: the particles within `radius` of p (forEachCandidateRange, then
    // collectWithin over each range, in that order) to list[0], ... (never past list[last]);
    // returns the count (> last + 1: overflowed). What the solver's neighbour lists use.
    std::uint32_t collectNear(const Vec3& p, double radius, std::uint32_t* list, std::uint32_t last) const;

private:
    static constexpr std::uint32_t noRow = 0xffffffffu, noSpan = 0xffffffffu;
    struct Row {
        std::int64_t key;         // z * ny + y; the sentinel after the last row holds INT64_MAX
        std::int32_t xmin, xmax;  // occupied x-cells
        std::uint32_t cell;       // first of the row's cells in cellX_ / cellStart_
        std::uint32_t span;       // offset of the row's table in spanStart_, or noSpan
    };

    int clampCell(double offset, int n) const { return clampIndex(std::floor(offset * invCell_), n); }
    static int clampIndex(double c, int n) {  // c integral; clamped in double (no int overflow)
        return c < 0.0 ? 0 : (c >= n ? n - 1 : static_cast<int>(c));
    }
    std::uint32_t findRow(std::int64_t key) const {
        for (std::size_t s = slotOf(key);; s = (s + 1) & hashMask_) {
            const std::uint32_t r = hash_[s];
            if (r == noRow || rows_[r].key == key) return r;
        }
    }
    std::size_t slotOf(std::int64_t key) const {  // Fibonacci hashing
        return std::size_t((std::uint64_t(key) * 0x9E3779B97F4A7C15ull) >> hashShift_);
    }
    std::uint32_t collectRange(const Vec3& p, double r2max, std::uint32_t b, std::uint32_t e, std::uint32_t* list,
                               std::uint32_t c, std::uint32_t last) const;
    void sortByKey();
    void indexCells();

    Vec3 origin_ = Vec3::Zero();
    double cell_ = 1.0, invCell_ = 1.0;
    double slack_ = 1e-9;  // cell units; > the rounding of (x - origin) / cell over the grid
    int nx_ = 1, ny_ = 1, nz_ = 1;
    std::vector<std::uint32_t> order_;
    std::vector<std::uint64_t> key_, keyTmp_;  // cell key of each particle; sorted after build
    std::vector<std::uint32_t> orderTmp_;      // radix sort scratch
    std::vector<std::int32_t> cellX_;          // occupied cells in key order: x index ...
    std::vector<std::uint32_t> cellStart_;     // ... and first position in order_ (+ sentinel n)
    std::vector<Row> rows_;                    // occupied (y, z) rows in key order (+ sentinel)
    std::vector<std::uint32_t> spanStart_;     // per dense row: order_ start of x = xmin .. xmax + 1
    std::vector<std::uint32_t> hash_;          // open addressing (linear probing): rows_ index
    std::size_t hashMask_ = 0;
    int hashShift_ = 63;
    std::vector<double> sortedX_, sortedY_, sortedZ_;  // x[order_[k]] by component
};

// Runs f(i) for every particle index in [0, n), OpenMP-parallel (static schedule).
// Gather-style pair loops put the neighbour walk inside f, each i writing only its own
// outputs, so results do not depend on the thread count.
// Below parallelMinParticles the loop runs on the calling thread: a parallel region costs
// a barrier, and on a loaded machine a barrier waits for a descheduled thread (ms), far
// longer than a small loop. Results are identical either way.
constexpr std::int64_t parallelMinParticles = 4096;

// Chunks are handed out dynamically: on a shared machine a static split waits for the
// thread whose core is busy. Each i is computed the same
// way whichever thread takes it, so results stay independent of the schedule.
template <class F>
void forEachParticle(std::size_t n, F&& f) {
    const auto count = static_cast<std::int64_t>(n);
#pragma omp parallel for schedule(dynamic, 512) if (count >= parallelMinParticles)
    for (std::int64_t i = 0; i < count; ++i) f(static_cast<std::size_t>(i));
}

}  // namespace sabo::solver
