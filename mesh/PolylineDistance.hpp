#pragma once
// Distance from a point to a polyline, exact up to a cut-off, for mesh size
// fields evaluated millions of times: segments are binned in a uniform grid of
// cut-off-sized buckets, so a query looks at the 3 x 3 buckets around it only.
#include "terrain/Geometry.hpp"

#include <vector>

namespace sabo::mesh {

class PolylineDistance {
public:
    // line: one point or more; cutoff > 0 (m).
    PolylineDistance(std::vector<Vec2> line, double cutoff);
    // Exact distance if it is <= cutoff; otherwise some value > cutoff (possibly infinity).
    double operator()(Vec2 p) const;

private:
    std::vector<Vec2> line_;
    double cutoff_;
    BoundingBox box_;  // bucket grid extent
    int nbx_ = 0, nby_ = 0;
    std::vector<std::vector<int>> buckets_;  // segment indices (i: line_[i] to line_[i + 1])
};

// Distance from p to segment ab.
double segmentDistance(Vec2 p, Vec2 a, Vec2 b);

}  // namespace sabo::mesh
