#include "solver/boundary/PlanFootprint.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

namespace sabo::solver {

namespace {
constexpr double kTolerance = 1e-9;  // of a barycentric coordinate
constexpr std::int64_t kMaxBins = 4'000'000;

// Bins [i0, i1] along one axis (n bins of `cell` from `origin`) that [lo, hi] padded by
// `pad` touches.
void binRange(double lo, double hi, double pad, double origin, double cell, int n, int& i0, int& i1) {
    i0 = std::clamp(int(std::floor((lo - pad - origin) / cell)), 0, n - 1);
    i1 = std::clamp(int(std::floor((hi + pad - origin) / cell)), 0, n - 1);
}
}  // namespace

PlanFootprint::PlanFootprint(const TriangleSurface& s, int part) {
    double xlo = std::numeric_limits<double>::infinity(), ylo = xlo, xhi = -xlo, yhi = -xlo;
    zMin_ = xlo;
    double areaSum = 0;
    std::vector<std::uint32_t> kept;  // surface triangle of each tri_
    for (std::size_t t = 0; t < s.triangles.size(); ++t) {
        if (part >= 0 && s.part[t] != part) continue;
        const Vec3 &a = s.nodes[s.triangles[t][0]], &b = s.nodes[s.triangles[t][1]], &c = s.nodes[s.triangles[t][2]];
        const double twiceArea = (b.x() - a.x()) * (c.y() - a.y()) - (b.y() - a.y()) * (c.x() - a.x());
        const double size2 = std::max({(b - a).head<2>().squaredNorm(), (c - b).head<2>().squaredNorm(),
                                       (a - c).head<2>().squaredNorm()});
        zMin_ = std::min({zMin_, a.z(), b.z(), c.z()});
        if (!(std::abs(twiceArea) > 1e-12 * size2)) continue;  // edge-on from above: no plan area
        tri_.push_back({a.x(), a.y(), b.x(), b.y(), c.x(), c.y(), 1.0 / twiceArea});
        kept.push_back(std::uint32_t(t));
        areaSum += 0.5 * std::abs(twiceArea);
        xlo = std::min({xlo, a.x(), b.x(), c.x()}), xhi = std::max({xhi, a.x(), b.x(), c.x()});
        ylo = std::min({ylo, a.y(), b.y(), c.y()}), yhi = std::max({yhi, a.y(), b.y(), c.y()});
    }
    if (tri_.empty()) return;
    // Bins of about two triangles' size: a few triangles per query.
    cell_ = std::max(2.0 * std::sqrt(areaSum / double(tri_.size())), 1e-9 * std::max(xhi - xlo, yhi - ylo));
    while (double(std::ceil((xhi - xlo) / cell_) + 1) * double(std::ceil((yhi - ylo) / cell_) + 1) > double(kMaxBins))
        cell_ *= 2;
    x0_ = xlo, y0_ = ylo;
    nx_ = int((xhi - xlo) / cell_) + 1, ny_ = int((yhi - ylo) / cell_) + 1;
    const double pad = kTolerance * cell_;  // a point on a triangle's edge finds it from either bin
    std::vector<std::uint32_t> count(std::size_t(nx_) * ny_ + 1, 0);
    auto forBins = [&](const Tri& t, auto&& f) {
        int i0, i1, j0, j1;
        binRange(std::min({t.ax, t.bx, t.cx}), std::max({t.ax, t.bx, t.cx}), pad, x0_, cell_, nx_, i0, i1);
        binRange(std::min({t.ay, t.by, t.cy}), std::max({t.ay, t.by, t.cy}), pad, y0_, cell_, ny_, j0, j1);
        for (int j = j0; j <= j1; ++j)
            for (int i = i0; i <= i1; ++i) f(std::size_t(j) * nx_ + i);
    };
    for (const Tri& t : tri_) forBins(t, [&](std::size_t b) { ++count[b + 1]; });
    for (std::size_t b = 1; b < count.size(); ++b) count[b] += count[b - 1];
    binStart_ = count;
    binTri_.resize(binStart_.back());
    for (std::size_t k = 0; k < tri_.size(); ++k) forBins(tri_[k], [&](std::size_t b) { binTri_[count[b]++] = std::uint32_t(k); });
    classifyBins(s, kept);
}

// The outline of the footprint lies on the edges where the covering changes: an edge of one
// triangle (seen from above), a fold (two triangles of opposite plan orientation) or an
// edge of more than two. A bin that no such edge comes near (its bounding box, padded) lies
// wholly inside or wholly outside, as its centre does.
void PlanFootprint::classifyBins(const TriangleSurface& s, const std::vector<std::uint32_t>& kept) {
    struct Use {
        int count = 0, orientation = 0;
    };
    std::map<std::pair<int, int>, Use> edges;
    for (std::size_t k = 0; k < kept.size(); ++k) {
        const auto& t = s.triangles[kept[k]];
        const int sign = tri_[k].inv2A > 0 ? 1 : -1;
        for (int e = 0; e < 3; ++e) {
            const int a = t[e], b = t[(e + 1) % 3];
            Use& u = edges[{std::min(a, b), std::max(a, b)}];
            ++u.count;
            u.orientation += sign;
        }
    }
    binKind_.assign(std::size_t(nx_) * ny_, 0);
    std::vector<std::uint8_t> crossed(binKind_.size(), 0);
    const double pad = 1e-6 * cell_;
    for (const auto& [e, u] : edges) {
        if (u.count == 2 && u.orientation != 0) continue;  // inside one sheet
        const Vec3 &a = s.nodes[e.first], &b = s.nodes[e.second];
        int i0, i1, j0, j1;
        binRange(std::min(a.x(), b.x()), std::max(a.x(), b.x()), pad, x0_, cell_, nx_, i0, i1);
        binRange(std::min(a.y(), b.y()), std::max(a.y(), b.y()), pad, y0_, cell_, ny_, j0, j1);
        for (int j = j0; j <= j1; ++j)
            for (int i = i0; i <= i1; ++i) crossed[std::size_t(j) * nx_ + i] = 1;
    }
    for (int j = 0; j < ny_; ++j)
        for (int i = 0; i < nx_; ++i) {
            const std::size_t b = std::size_t(j) * nx_ + i;
            if (crossed[b]) continue;
            binKind_[b] = containsByTriangles(b, x0_ + (i + 0.5) * cell_, y0_ + (j + 0.5) * cell_) ? 1 : 2;
        }
}

bool PlanFootprint::contains(double x, double y) const {
    if (tri_.empty() || !(x >= x0_ - kTolerance * cell_ && y >= y0_ - kTolerance * cell_)) return false;
    const double fi = std::floor((x - x0_) / cell_), fj = std::floor((y - y0_) / cell_);
    if (!(fi < nx_ + 1.0 && fj < ny_ + 1.0)) return false;  // also NaN
    const int i = std::min(int(fi), nx_ - 1), j = std::min(int(fj), ny_ - 1);
    const std::size_t b = std::size_t(std::max(j, 0)) * nx_ + std::max(i, 0);
    // A point beyond the last bins (within their rounding) is not in a whole bin.
    const bool inGrid = fi >= 0 && fj >= 0 && fi < nx_ && fj < ny_;
    if (inGrid && binKind_[b] != 0) return binKind_[b] == 1;
    return containsByTriangles(b, x, y);
}

bool PlanFootprint::containsByTriangles(std::size_t b, double x, double y) const {
    for (std::uint32_t k = binStart_[b]; k < binStart_[b + 1]; ++k) {
        const Tri& t = tri_[binTri_[k]];
        // Barycentric coordinates of (x, y); all >= 0 inside (either orientation).
        const double l1 = ((t.cx - t.bx) * (y - t.by) - (t.cy - t.by) * (x - t.bx)) * t.inv2A;
        const double l2 = ((t.ax - t.cx) * (y - t.cy) - (t.ay - t.cy) * (x - t.cx)) * t.inv2A;
        const double l3 = 1.0 - l1 - l2;
        if (l1 >= -kTolerance && l2 >= -kTolerance && l3 >= -kTolerance) return true;
    }
    return false;
}

}  // namespace sabo::solver
