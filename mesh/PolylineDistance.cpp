#include "mesh/PolylineDistance.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace sabo::mesh {

double segmentDistance(Vec2 p, Vec2 a, Vec2 b) {
    const Vec2 ab = b - a;
    const double len2 = dot(ab, ab);
    const double t = len2 > 0 ? std::clamp(dot(p - a, ab) / len2, 0.0, 1.0) : 0.0;
    return norm(p - (a + t * ab));
}

PolylineDistance::PolylineDistance(std::vector<Vec2> line, double cutoff)
    : line_(std::move(line)), cutoff_(cutoff) {
    if (line_.empty()) throw std::invalid_argument("PolylineDistance: empty polyline");
    if (!(cutoff_ > 0)) throw std::invalid_argument("PolylineDistance: cutoff must be > 0");
    if (line_.size() == 1) line_.push_back(line_.front());  // a point: one degenerate segment
    for (const Vec2& p : line_) box_.add(p);
    nbx_ = static_cast<int>(std::floor(box_.width() / cutoff_)) + 1;
    nby_ = static_cast<int>(std::floor(box_.height() / cutoff_)) + 1;
    buckets_.resize(static_cast<std::size_t>(nbx_) * nby_);
    auto bucketOf = [&](double v, double lo, int n) {
        return std::clamp(static_cast<int>(std::floor((v - lo) / cutoff_)), 0, n - 1);
    };
    for (std::size_t s = 0; s + 1 < line_.size(); ++s) {
        // Every bucket the segment's box overlaps: a superset of those it crosses.
        const Vec2 a = line_[s], b = line_[s + 1];
        const int i0 = bucketOf(std::min(a.x, b.x), box_.xmin, nbx_), i1 = bucketOf(std::max(a.x, b.x), box_.xmin, nbx_);
        const int j0 = bucketOf(std::min(a.y, b.y), box_.ymin, nby_), j1 = bucketOf(std::max(a.y, b.y), box_.ymin, nby_);
        for (int j = j0; j <= j1; ++j)
            for (int i = i0; i <= i1; ++i) buckets_[static_cast<std::size_t>(j) * nbx_ + i].push_back(static_cast<int>(s));
    }
}

double PolylineDistance::operator()(Vec2 p) const {
    // Segments within cutoff of p lie in the buckets within one of p's bucket.
    const int bi = static_cast<int>(std::floor((p.x - box_.xmin) / cutoff_));
    const int bj = static_cast<int>(std::floor((p.y - box_.ymin) / cutoff_));
    double best = INFINITY;
    for (int j = std::max(0, bj - 1); j <= std::min(nby_ - 1, bj + 1); ++j)
        for (int i = std::max(0, bi - 1); i <= std::min(nbx_ - 1, bi + 1); ++i)
            for (int s : buckets_[static_cast<std::size_t>(j) * nbx_ + i])
                best = std::min(best, segmentDistance(p, line_[s], line_[s + 1]));
    return best;
}

}  // namespace sabo::mesh
