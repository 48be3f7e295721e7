#pragma once
// Scattered points -> continuous surface, on a Delaunay triangulation (CGAL, kept out of
// this header behind a pimpl). Three interpolants, all exact at the data points:
//  - NaturalNeighbour: Sibson's natural-neighbour coordinates, C0 (Sibson 1981, "A brief
//    description of natural neighbour interpolation"); CGAL natural_neighbor_coordinates_2.
//  - Linear: barycentric interpolation in the containing Delaunay triangle (TIN), C0.
//  - SibsonC1: Sibson's C1 interpolant with gradients fitted by Sibson's weighted least
//    squares (Farin 1990; CGAL sibson_c1_interpolation + sibson_gradient_fitting), clamped to
//    the range of the natural neighbours' values because the C1 term overshoots at breaklines.
// Outside the convex hull of the points there is no value (nullopt / NaN), nor in the faces
// peeled off its rim: those exposed to the outside across an edge longer than 4 times the
// median edge (the long hull edges that join the outermost points of a survey's edge).
#include "terrain/Geometry.hpp"
#include "terrain/Heightfield.hpp"
#include "terrain/PointCloud.hpp"

#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace sabo {

enum class InterpolationMethod { NaturalNeighbour, Linear, SibsonC1 };

std::string toString(InterpolationMethod m);  // "natural_neighbour", "linear", "sibson_c1"
std::optional<InterpolationMethod> methodFromString(const std::string& name);

class SurfaceInterpolator {
public:
    // Triangulates the points (expects cleaned points: finite, no duplicate x/y; later
    // duplicates are ignored). Throws InputError when the points span no area.
    explicit SurfaceInterpolator(const PointCloud& cloud);
    ~SurfaceInterpolator();
    SurfaceInterpolator(const SurfaceInterpolator&) = delete;
    SurfaceInterpolator& operator=(const SurfaceInterpolator&) = delete;

    // Value at (x, y); nullopt outside the convex hull and the peeled rim. Thread-safe (read-only).
    std::optional<double> at(double x, double y, InterpolationMethod m) const;
    // Cell-centre values on `grid`, NaN where at() has none; OpenMP-parallel over rows, each
    // thread walking from the previous cell's triangle. The result carries the points' CRS.
    Heightfield grid(const GridSpec& grid, InterpolationMethod m) const;

    BoundingBox hullBox() const;
    std::vector<Vec2> hull() const;  // convex hull vertices, counter-clockwise

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

struct LeaveOutResult {
    std::size_t withheld = 0;  // withheld points that lie inside the reduced hull (evaluated)
    double rmse = 0, maxAbs = 0;
};

// The points leaveOutCheck withholds: round(fraction * n) distinct indices drawn by a
// Fisher-Yates shuffle on std::mt19937(seed), identical on every platform. Throws
// InputError unless 0 < fraction < 1 leaves at least one point out and three in.
std::vector<std::size_t> leaveOutSelection(std::size_t n, double fraction, unsigned seed);

// Cross-validation: withholds the leaveOutSelection points, builds the surface from the
// rest and reports the error at the withheld points inside its hull.
LeaveOutResult leaveOutCheck(const PointCloud& cloud, double fraction, unsigned seed,
                             InterpolationMethod m);
// The same check for several methods on one triangulation of the rest: result k is
// methods[k]'s, equal to leaveOutCheck(cloud, fraction, seed, methods[k]).
std::vector<LeaveOutResult> leaveOutCheck(const PointCloud& cloud, double fraction, unsigned seed,
                                          const std::vector<InterpolationMethod>& methods);

}  // namespace sabo
