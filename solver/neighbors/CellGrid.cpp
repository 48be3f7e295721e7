#include "solver/neighbors/CellGrid.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#if defined(__AVX512F__) && defined(__AVX512VL__)
#include <immintrin.h>
#endif

#include "solver/core/MulAdd.hpp"

namespace sabo::solver {

void CellGrid::build(const std::vector<Vec3>& x, double cellSize) {
    if (!(cellSize > 0.0)) throw std::invalid_argument("CellGrid: cell size must be > 0");
    const std::size_t n = x.size();
    if (n >= noRow) throw std::invalid_argument("CellGrid: more than 2^32 - 2 particles");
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
    // Cells per axis in double first: an extent of 1e300 must not overflow an integer.
    auto cells = [&](double extent) { return std::floor(extent * invCell_) + 1.0; };
    const double nx = cells(hi.x() - lo.x()), ny = cells(hi.y() - lo.y()), nz = cells(hi.z() - lo.z());
    // 64-bit cell keys: a box of 2^62 cells is 1.6e6 cells a side (1,600 km at 1 m).
    if (!(nx * ny * nz < 0x1p62))
        throw std::runtime_error("CellGrid: particles spread over " + std::to_string(nx) + " x " +
                                 std::to_string(ny) + " x " + std::to_string(nz) +
                                 " cells (more than 2^62); particles have escaped the domain");
    nx_ = int(nx), ny_ = int(ny), nz_ = int(nz);
    // A few ulps of the largest cell coordinate, with a wide margin.
    slack_ = 1e-9 * (1.0 + std::max({nx, ny, nz}));

    key_.resize(n);
    forEachParticle(n, [&](std::size_t i) {
        const Vec3& p = x[i];
        key_[i] = (std::uint64_t(clampCell(p.z() - lo.z(), nz_)) * std::uint64_t(ny_) +
                   std::uint64_t(clampCell(p.y() - lo.y(), ny_))) * std::uint64_t(nx_) +
                  std::uint64_t(clampCell(p.x() - lo.x(), nx_));
    });
    sortByKey();
    indexCells();
    sortedX_.resize(n);
    sortedY_.resize(n);
    sortedZ_.resize(n);
    forEachParticle(n, [&](std::size_t k) {
        const Vec3& p = x[order_[k]];
        sortedX_[k] = p.x(), sortedY_[k] = p.y(), sortedZ_[k] = p.z();
    });
}

// Stable LSD radix sort of (key, index), passes of up to 11 bits over the key's significant
// bits; a pass whose digit is the same for every key is skipped. O(n) per pass, whatever the
// bounding box. Keys already in order (the step after the solver reordered its particles)
// skip the sort.
void CellGrid::sortByKey() {
    const std::size_t n = key_.size();
    order_.resize(n);
    for (std::size_t i = 0; i < n; ++i) order_[i] = std::uint32_t(i);
    bool sorted = true;
    for (std::size_t i = 1; i < n && sorted; ++i) sorted = key_[i - 1] <= key_[i];
    if (sorted) return;
    const std::uint64_t maxKey = std::uint64_t(nx_) * std::uint64_t(ny_) * std::uint64_t(nz_) - 1;
    const int bits = maxKey == 0 ? 1 : 64 - __builtin_clzll(maxKey);
    const int passes = (bits + 10) / 11, digit = (bits + passes - 1) / passes;
    const std::uint64_t mask = (std::uint64_t(1) << digit) - 1;
    keyTmp_.resize(n);
    orderTmp_.resize(n);
    std::uint32_t count[2049];
    for (int pass = 0; pass < passes; ++pass) {
        const int shift = pass * digit;
        std::fill(count, count + mask + 2, 0u);
        for (std::size_t i = 0; i < n; ++i) ++count[((key_[i] >> shift) & mask) + 1];
        if (count[((key_[0] >> shift) & mask) + 1] == n) continue;  // one digit: already in order
        for (std::uint64_t d = 1; d <= mask; ++d) count[d] += count[d - 1];
        for (std::size_t i = 0; i < n; ++i) {
            const std::uint32_t to = count[(key_[i] >> shift) & mask]++;
            keyTmp_[to] = key_[i];
            orderTmp_[to] = order_[i];
        }
        key_.swap(keyTmp_);
        order_.swap(orderTmp_);
    }
}

// From the sorted keys: the occupied cells, the occupied rows with their x-spans, and the
// row hash. Only the rows' dense tables depend on the spans, and a table is made only for a
// row whose span is at most 2 x its occupied cells + 8, so every buffer stays O(n).
void CellGrid::indexCells() {
    const std::size_t n = key_.size();
    cellX_.clear();
    cellStart_.clear();
    rows_.clear();
    spanStart_.clear();
    const std::uint64_t nx = std::uint64_t(nx_);
    std::uint64_t prev = ~std::uint64_t(0);
    for (std::size_t k = 0; k < n; ++k) {
        const std::uint64_t key = key_[k];
        if (key == prev) continue;
        prev = key;
        const std::int64_t row = std::int64_t(key / nx);
        const auto cx = std::int32_t(key - std::uint64_t(row) * nx);
        if (rows_.empty() || rows_.back().key != row)
            rows_.push_back({row, cx, cx, std::uint32_t(cellX_.size()), noSpan});
        rows_.back().xmax = cx;
        cellX_.push_back(cx);
        cellStart_.push_back(std::uint32_t(k));
    }
    const auto cells = std::uint32_t(cellX_.size());
    cellX_.push_back(std::numeric_limits<std::int32_t>::max());
    cellStart_.push_back(std::uint32_t(n));
    rows_.push_back({std::numeric_limits<std::int64_t>::max(), 0, -1, cells, noSpan});
    const std::size_t rowCount = rows_.size() - 1;
    for (std::size_t r = 0; r < rowCount; ++r) {
        Row& row = rows_[r];
        const std::uint32_t first = row.cell, last = rows_[r + 1].cell;
        const auto span = std::uint32_t(row.xmax - row.xmin) + 1;
        if (span > 2 * (last - first) + 8) continue;  // mostly empty: binary search
        row.span = std::uint32_t(spanStart_.size());
        std::uint32_t c = first;
        for (std::int32_t cx = row.xmin; cx <= row.xmax + 1; ++cx) {
            while (c < last && cellX_[c] < cx) ++c;
            spanStart_.push_back(cellStart_[c]);
        }
    }
    std::size_t slots = 16;
    while (slots < 2 * rowCount) slots *= 2;
    hashMask_ = slots - 1;
    hashShift_ = 64 - __builtin_ctzll(slots);
    hash_.assign(slots, noRow);
    for (std::size_t r = 0; r < rowCount; ++r) {
        std::size_t s = slotOf(rows_[r].key);
        while (hash_[s] != noRow) s = (s + 1) & hashMask_;
        hash_[s] = std::uint32_t(r);
    }
}

std::size_t CellGrid::memoryBytes() const {
    return order_.capacity() * 4 + orderTmp_.capacity() * 4 + (key_.capacity() + keyTmp_.capacity()) * 8 +
           cellX_.capacity() * 4 + cellStart_.capacity() * 4 + rows_.capacity() * sizeof(Row) +
           spanStart_.capacity() * 4 + hash_.capacity() * 4 +
           (sortedX_.capacity() + sortedY_.capacity() + sortedZ_.capacity()) * 8;
}

// mulAdd (core/MulAdd.hpp): one rounding where the CPU has FMA, as the vector path: the
// same formula on every path of one build.
// The kernel of collectWithin and collectNear; inline, so collectNear hoists the
// broadcasts out of its ranges.
inline std::uint32_t CellGrid::collectRange(const Vec3& p, double r2max, std::uint32_t b, std::uint32_t e,
                                            std::uint32_t* list, std::uint32_t c, std::uint32_t last) const {
    const double *sx = sortedX_.data(), *sy = sortedY_.data(), *sz = sortedZ_.data();
    std::uint32_t k = b;
#if defined(__AVX512F__) && defined(__AVX512VL__) && defined(__FMA__)
    // Compress-store the indices of the candidates within reach, 8 at a time, while the
    // list has room for all 8; the last 1-7 of the range in one masked step (most ranges
    // are a row of a few cells: short).
    const __m512d px = _mm512_set1_pd(p.x()), py = _mm512_set1_pd(p.y()), pz = _mm512_set1_pd(p.z());
    const __m512d r2v = _mm512_set1_pd(r2max);
    const std::uint32_t* order = order_.data();
    for (; k < e && c + 8 <= last + 1; k += 8) {
        const __mmask8 lanes = e - k >= 8 ? __mmask8(0xff) : __mmask8((1u << (e - k)) - 1u);
        const __m512d dx = _mm512_sub_pd(px, _mm512_maskz_loadu_pd(lanes, sx + k));
        const __m512d dy = _mm512_sub_pd(py, _mm512_maskz_loadu_pd(lanes, sy + k));
        const __m512d dz = _mm512_sub_pd(pz, _mm512_maskz_loadu_pd(lanes, sz + k));
        const __m512d r2 = _mm512_fmadd_pd(dx, dx, _mm512_fmadd_pd(dy, dy, _mm512_mul_pd(dz, dz)));
        const __mmask8 within = _mm512_mask_cmp_pd_mask(lanes, r2, r2v, _CMP_LT_OQ);
        const __m256i idx = _mm256_maskz_loadu_epi32(lanes, order + k);
        _mm256_mask_compressstoreu_epi32(list + c, within, idx);
        c += std::uint32_t(__builtin_popcount(within));
    }
    if (k > e) k = e;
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

std::uint32_t CellGrid::collectWithin(const Vec3& p, double r2max, std::uint32_t b, std::uint32_t e,
                                      std::uint32_t* list, std::uint32_t c, std::uint32_t last) const {
    return collectRange(p, r2max, b, e, list, c, last);
}

// Ranges first, then the candidates: the rows' square roots do not wait on the stores.
std::uint32_t CellGrid::collectNear(const Vec3& p, double radius, std::uint32_t* list, std::uint32_t last) const {
    constexpr int batch = 32;
    std::uint32_t begin[batch], end[batch];
    int ranges = 0;
    std::uint32_t c = 0;
    const double r2max = radius * radius;
    forEachCandidateRange(p, radius, [&](std::uint32_t b, std::uint32_t e) {
        if (ranges == batch) {
            for (int r = 0; r < ranges; ++r) c = collectRange(p, r2max, begin[r], end[r], list, c, last);
            ranges = 0;
        }
        begin[ranges] = b, end[ranges++] = e;
    });
    for (int r = 0; r < ranges; ++r) c = collectRange(p, r2max, begin[r], end[r], list, c, last);
    return c;
}

}  // namespace sabo::solver
