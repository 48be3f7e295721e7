#include "solver/neighbors/CellGrid.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#if defined(__AVX512F__) && defined(__AVX512VL__)
#include <immintrin.h>
#endif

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
    sortedX_.resize(n);
    sortedY_.resize(n);
    sortedZ_.resize(n);
    forEachParticle(n, [&](std::size_t k) {
        const Vec3& p = x[order_[k]];
        sortedX_[k] = p.x(), sortedY_[k] = p.y(), sortedZ_[k] = p.z();
    });
}

namespace {
// a b + c rounded once where the CPU has FMA (as the vector path), else twice (as the
// compiler would): the same formula on every path of one build.
inline double mulAdd(double a, double b, double c) {
#if defined(__FMA__)
    return std::fma(a, b, c);
#else
    return a * b + c;
#endif
}
}  // namespace

std::uint32_t CellGrid::collectWithin(const Vec3& p, double r2max, std::uint32_t b, std::uint32_t e,
                                      std::uint32_t* list, std::uint32_t c, std::uint32_t last) const {
    const double *sx = sortedX_.data(), *sy = sortedY_.data(), *sz = sortedZ_.data();
    std::uint32_t k = b;
#if defined(__AVX512F__) && defined(__AVX512VL__) && defined(__FMA__)
    // Compress-store the indices of the candidates within reach, 8 at a time, while the
    // list has room for all 8.
    const __m512d px = _mm512_set1_pd(p.x()), py = _mm512_set1_pd(p.y()), pz = _mm512_set1_pd(p.z());
    const __m512d r2v = _mm512_set1_pd(r2max);
    for (; k + 8 <= e && c + 8 <= last + 1; k += 8) {
        const __m512d dx = _mm512_sub_pd(px, _mm512_loadu_pd(sx + k));
        const __m512d dy = _mm512_sub_pd(py, _mm512_loadu_pd(sy + k));
        const __m512d dz = _mm512_sub_pd(pz, _mm512_loadu_pd(sz + k));
        const __m512d r2 = _mm512_fmadd_pd(dx, dx, _mm512_fmadd_pd(dy, dy, _mm512_mul_pd(dz, dz)));
        const __mmask8 within = _mm512_cmp_pd_mask(r2, r2v, _CMP_LT_OQ);
        const __m256i idx = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(order_.data() + k));
        _mm256_mask_compressstoreu_epi32(list + c, within, idx);
        c += std::uint32_t(__builtin_popcount(within));
    }
#endif
    // Branch-free: every candidate is written, only those within reach advance c (a branch
    // on r mispredicts for a third of them); overflow piles onto list[last].
    for (; k < e; ++k) {
        const double dx = p.x() - sx[k], dy = p.y() - sy[k], dz = p.z() - sz[k];
        list[std::min(c, last)] = order_[k];
        c += mulAdd(dx, dx, mulAdd(dy, dy, dz * dz)) < r2max ? 1u : 0u;
    }
    return c;
}

}  // namespace sabo::solver
