#include "terrain/Interpolate.hpp"

#include "core/Error.hpp"

#include <CGAL/Delaunay_triangulation_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Interpolation_gradient_fitting_traits_2.h>
#include <CGAL/Interpolation_traits_2.h>
#include <CGAL/Triangulation_face_base_with_info_2.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>
#include <CGAL/interpolation_functions.h>
#include <CGAL/natural_neighbor_coordinates_2.h>
#include <CGAL/sibson_gradient_fitting.h>
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numeric>
#include <random>

namespace sabo {

std::string toString(InterpolationMethod m) {
    switch (m) {
    case InterpolationMethod::NaturalNeighbour: return "natural_neighbour";
    case InterpolationMethod::Linear: return "linear";
    case InterpolationMethod::SibsonC1: return "sibson_c1";
    }
    return "?";
}

std::optional<InterpolationMethod> methodFromString(const std::string& name) {
    for (auto m : {InterpolationMethod::NaturalNeighbour, InterpolationMethod::Linear,
                   InterpolationMethod::SibsonC1})
        if (toString(m) == name) return m;
    return std::nullopt;
}

namespace {

// Exact predicates keep the triangulation valid for near-degenerate input (GIS grids are
// full of co-circular points); constructions (circumcentres, areas) are plain doubles.
using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Vb = CGAL::Triangulation_vertex_base_with_info_2<std::uint32_t, K>;
// A face's info: true when it is peeled off the rim (Impl::peelRim), outside the surface.
using Fb = CGAL::Triangulation_face_base_with_info_2<bool, K>;
using Tds = CGAL::Triangulation_data_structure_2<Vb, Fb>;
using Dt = CGAL::Delaunay_triangulation_2<K, Tds>;
using Point = K::Point_2;
using Vector = K::Vector_2;
using VH = Dt::Vertex_handle;
using FH = Dt::Face_handle;
using Coord = std::pair<VH, double>;

// CGAL's interpolation functions look values and gradients up through functors.
struct ValueOf {
    const std::vector<double>* z;
    std::pair<double, bool> operator()(const VH& v) const { return {(*z)[v->info()], true}; }
};
struct GradientOf {
    const std::vector<Vector>* g;
    std::pair<Vector, bool> operator()(const VH& v) const { return {(*g)[v->info()], true}; }
};

// Per-thread scratch reused across queries, and the walk hint (last face found).
struct Query {
    FH hint;
    std::vector<Dt::Edge> hole;
    std::vector<Coord> coords;
};

}  // namespace

struct SurfaceInterpolator::Impl {
    Dt dt;
    // Local origin: UTM northings are ~3e6 m, and circumcentre/area constructions lose
    // digits there; shifting to the centre of the data keeps them at round-off of metres.
    double ox = 0, oy = 0;
    std::vector<double> z;      // by vertex info
    std::vector<Vector> grad;   // by vertex info (for SibsonC1)
    Crs crs;

    void fitGradients();
    void peelRim();
    Vector planeGradient(VH v) const;
    std::optional<double> eval(const Point& p, InterpolationMethod m, Query& q) const;
    double barycentric(FH f, const Point& p) const;
};

// Barycentric (TIN) value in a finite face; exact for planes up to round-off.
double SurfaceInterpolator::Impl::barycentric(FH f, const Point& p) const {
    const Point& a = f->vertex(0)->point();
    const Point& b = f->vertex(1)->point();
    const Point& c = f->vertex(2)->point();
    const double area = (b.x() - a.x()) * (c.y() - a.y()) - (b.y() - a.y()) * (c.x() - a.x());
    const double la = ((b.x() - p.x()) * (c.y() - p.y()) - (b.y() - p.y()) * (c.x() - p.x())) / area;
    const double lb = ((c.x() - p.x()) * (a.y() - p.y()) - (c.y() - p.y()) * (a.x() - p.x())) / area;
    const double lc = 1.0 - la - lb;
    return la * z[f->vertex(0)->info()] + lb * z[f->vertex(1)->info()] + lc * z[f->vertex(2)->info()];
}

std::optional<double> SurfaceInterpolator::Impl::eval(const Point& p, InterpolationMethod m,
                                                      Query& q) const {
    Dt::Locate_type lt;
    int li = 0;
    FH f = dt.locate(p, lt, li, q.hint);
    q.hint = f;
    if (lt == Dt::OUTSIDE_CONVEX_HULL || lt == Dt::OUTSIDE_AFFINE_HULL) return std::nullopt;
    if (lt == Dt::VERTEX) return z[f->vertex(li)->info()];
    auto outside = [&](FH g) { return dt.is_infinite(g) || g->info(); };
    bool onHull = false;
    if (lt == Dt::EDGE) {  // edge (f, li): on the rim when either side is outside
        const FH g = f->neighbor(li);
        onHull = outside(f) || outside(g);
        if (outside(f)) f = g;
    }
    if (outside(f)) return std::nullopt;  // in a face peeled off the rim
    // On the hull, every method reduces to linear interpolation along the edge.
    if (m == InterpolationMethod::Linear || onHull) return barycentric(f, p);

    q.hole.clear();
    q.coords.clear();
    dt.get_boundary_of_conflicts(p, std::back_inserter(q.hole), f);
    const auto nn = CGAL::natural_neighbor_coordinates_2(dt, p, std::back_inserter(q.coords),
                                                         CGAL::Identity<Coord>(), q.hole.begin(),
                                                         q.hole.end());
    if (!nn.third || q.coords.empty() || !(nn.second > 0)) return barycentric(f, p);
    const double c0 = CGAL::linear_interpolation(q.coords.begin(), q.coords.end(), nn.second,
                                                 ValueOf{&z});
    if (m == InterpolationMethod::NaturalNeighbour) return c0;

    const auto c1 = CGAL::sibson_c1_interpolation(q.coords.begin(), q.coords.end(), nn.second, p,
                                                  ValueOf{&z}, GradientOf{&grad},
                                                  CGAL::Interpolation_traits_2<K>());
    if (!c1.second) return c0;
    double lo = INFINITY, hi = -INFINITY;
    for (const auto& [v, w] : q.coords) {
        lo = std::min(lo, z[v->info()]);
        hi = std::max(hi, z[v->info()]);
    }
    return std::clamp(c1.first, lo, hi);
}

// Least-squares plane through a vertex and its neighbours (weights 1/d^2): used where
// Sibson's fit is undefined, at convex-hull vertices. Reproduces planes exactly.
Vector SurfaceInterpolator::Impl::planeGradient(VH v) const {
    double sxx = 0, sxy = 0, syy = 0, sxz = 0, syz = 0;
    auto vc = dt.incident_vertices(v), done = vc;
    do {
        if (dt.is_infinite(vc)) continue;
        const double dx = vc->point().x() - v->point().x(), dy = vc->point().y() - v->point().y();
        const double dz = z[vc->info()] - z[v->info()];
        const double w = 1.0 / (dx * dx + dy * dy);
        sxx += w * dx * dx; sxy += w * dx * dy; syy += w * dy * dy;
        sxz += w * dx * dz; syz += w * dy * dz;
    } while (++vc != done);
    const double det = sxx * syy - sxy * sxy;
    if (std::abs(det) > 1e-12 * (sxx * syy)) return {(syy * sxz - sxy * syz) / det, (sxx * syz - sxy * sxz) / det};
    // All neighbours on one line through v: take the plane of a finite incident face.
    auto fc = dt.incident_faces(v), fdone = fc;
    do {
        if (dt.is_infinite(fc)) continue;
        const Point& a = fc->vertex(0)->point(); const Point& b = fc->vertex(1)->point();
        const Point& c = fc->vertex(2)->point();
        const double za = z[fc->vertex(0)->info()], zb = z[fc->vertex(1)->info()], zc = z[fc->vertex(2)->info()];
        const double area = (b.x() - a.x()) * (c.y() - a.y()) - (b.y() - a.y()) * (c.x() - a.x());
        return {((zb - za) * (c.y() - a.y()) - (zc - za) * (b.y() - a.y())) / area,
                ((zc - za) * (b.x() - a.x()) - (zb - za) * (c.x() - a.x())) / area};
    } while (++fc != fdone);
    return {0, 0};
}

void SurfaceInterpolator::Impl::fitGradients() {
    grad.assign(z.size(), Vector(0, 0));
    std::vector<bool> fitted(z.size(), false);
    std::vector<std::pair<VH, Vector>> out;
    // Sibson's gradient fitting skips convex-hull vertices (their Voronoi cells are unbounded).
    CGAL::sibson_gradient_fitting_nn_2(dt, std::back_inserter(out),
                                       CGAL::Identity<std::pair<VH, Vector>>(), ValueOf{&z},
                                       CGAL::Interpolation_gradient_fitting_traits_2<K>());
    for (const auto& [v, g] : out) {
        grad[v->info()] = g;
        fitted[v->info()] = true;
    }
    for (auto v = dt.finite_vertices_begin(); v != dt.finite_vertices_end(); ++v)
        if (!fitted[v->info()]) grad[v->info()] = planeGradient(v);
}

// The convex hull of survey points is not the surveyed area: where the points along an edge
// of the survey are not quite in line, the hull joins the outermost ones by edges hundreds of
// metres long, and the slivers under those edges mix heights from far apart (at Yohutagawa
// the DEM's last row differed from the one above by a median 3.6 m, 0.2 m inside). A rim face
// is peeled (no value) when it is exposed, across an edge longer than peelFactor times the
// median edge, to the outside or to a face already peeled; the peel stops at short edges, so
// it follows the survey's own outline and never reaches the long, thin faces between
// contour lines inside it.
void SurfaceInterpolator::Impl::peelRim() {
    constexpr double peelFactor = 4.0;
    auto length2 = [&](FH f, int i) {
        const Point& a = f->vertex(dt.cw(i))->point();
        const Point& b = f->vertex(dt.ccw(i))->point();
        return CGAL::squared_distance(a, b);
    };
    std::vector<double> lengths;
    for (auto e = dt.finite_edges_begin(); e != dt.finite_edges_end(); ++e)
        lengths.push_back(length2(e->first, e->second));
    for (auto f = dt.all_faces_begin(); f != dt.all_faces_end(); ++f) f->info() = false;
    if (lengths.empty()) return;
    std::nth_element(lengths.begin(), lengths.begin() + lengths.size() / 2, lengths.end());
    const double limit2 = peelFactor * peelFactor * lengths[lengths.size() / 2];
    std::vector<FH> front;
    auto expose = [&](FH from, int i) {  // the face across edge i of an outside face `from`
        const FH g = from->neighbor(i);
        if (dt.is_infinite(g) || g->info() || !(length2(from, i) > limit2)) return;
        g->info() = true;
        front.push_back(g);
    };
    for (auto f = dt.all_faces_begin(); f != dt.all_faces_end(); ++f)
        if (dt.is_infinite(f)) expose(f, f->index(dt.infinite_vertex()));
    while (!front.empty()) {
        const FH f = front.back();
        front.pop_back();
        for (int i = 0; i < 3; ++i) expose(f, i);
    }
    // A surface of rim faces only (a handful of far-apart points) keeps them all.
    const auto faces = dt.finite_face_handles();
    if (std::all_of(faces.begin(), faces.end(), [](FH f) { return f->info(); }))
        for (FH f : faces) f->info() = false;
}

SurfaceInterpolator::SurfaceInterpolator(const PointCloud& cloud) : impl_(std::make_unique<Impl>()) {
    BoundingBox box;
    for (std::size_t i = 0; i < cloud.size(); ++i)
        if (std::isfinite(cloud.x[i]) && std::isfinite(cloud.y[i]) && std::isfinite(cloud.z[i]))
            box.add({cloud.x[i], cloud.y[i]});
    if (!box.valid()) throw InputError("cannot build a surface: no valid points");
    impl_->ox = std::round(0.5 * (box.xmin + box.xmax));
    impl_->oy = std::round(0.5 * (box.ymin + box.ymax));
    impl_->crs = cloud.crs;
    std::vector<std::pair<Point, std::uint32_t>> pts;
    pts.reserve(cloud.size());
    for (std::size_t i = 0; i < cloud.size(); ++i) {
        if (!std::isfinite(cloud.x[i]) || !std::isfinite(cloud.y[i]) || !std::isfinite(cloud.z[i]))
            continue;
        pts.emplace_back(Point(cloud.x[i] - impl_->ox, cloud.y[i] - impl_->oy),
                         static_cast<std::uint32_t>(impl_->z.size()));
        impl_->z.push_back(cloud.z[i]);
    }
    impl_->dt.insert(pts.begin(), pts.end());  // spatially sorted insertion
    if (impl_->dt.dimension() < 2)
        throw InputError(fmt::format(
            "cannot build a surface from {} points: they do not span an area (need at least 3 "
            "points not on one line)",
            pts.size()));
    impl_->peelRim();
    impl_->fitGradients();
}

SurfaceInterpolator::~SurfaceInterpolator() = default;

std::optional<double> SurfaceInterpolator::at(double x, double y, InterpolationMethod m) const {
    Query q;
    return impl_->eval(Point(x - impl_->ox, y - impl_->oy), m, q);
}

Heightfield SurfaceInterpolator::grid(const GridSpec& spec, InterpolationMethod m) const {
    Heightfield hf(spec, impl_->crs);
    const Impl& s = *impl_;
#pragma omp parallel
    {
        Query q;  // per-thread hint and scratch
        FH rowStart;
#pragma omp for schedule(static)
        for (int j = 0; j < spec.ny; ++j) {
            q.hint = rowStart;  // start each row next to where the previous row started
            const double y = spec.centreY(j) - s.oy;
            for (int i = 0; i < spec.nx; ++i) {
                if (auto v = s.eval(Point(spec.centreX(i) - s.ox, y), m, q))
                    hf.at(i, j) = static_cast<float>(*v);
                if (i == 0) rowStart = q.hint;
            }
        }
    }
    return hf;
}

std::vector<Vec2> SurfaceInterpolator::hull() const {
    std::vector<Vec2> ring;
    auto vc = impl_->dt.incident_vertices(impl_->dt.infinite_vertex()), done = vc;
    do {
        ring.push_back({vc->point().x() + impl_->ox, vc->point().y() + impl_->oy});
    } while (++vc != done);
    if (signedArea(ring) < 0) std::reverse(ring.begin(), ring.end());
    return ring;
}

BoundingBox SurfaceInterpolator::hullBox() const {
    BoundingBox box;
    for (const Vec2& p : hull()) box.add(p);
    return box;
}

std::vector<std::size_t> leaveOutSelection(std::size_t n, double fraction, unsigned seed) {
    const auto k = static_cast<std::size_t>(std::llround(fraction * static_cast<double>(n)));
    if (!(fraction > 0 && fraction < 1) || k == 0 || n - k < 3)
        throw InputError(fmt::format(
            "leave-out check: fraction {} of {} points leaves nothing to withhold or too few to "
            "interpolate (expected 0 < fraction < 1)",
            fraction, n));
    // Our own index draw rather than std::shuffle, whose use of the engine is
    // implementation-defined. r = floor(u32 * (i + 1) / 2^32) is uniform in [0, i].
    std::mt19937 rng(seed);
    std::vector<std::size_t> order(n);
    std::iota(order.begin(), order.end(), 0);
    for (std::size_t i = n - 1; i > 0; --i) {
        const auto r = static_cast<std::size_t>((static_cast<std::uint64_t>(rng()) * (i + 1)) >> 32);
        std::swap(order[i], order[r]);
    }
    order.resize(k);
    return order;
}

LeaveOutResult leaveOutCheck(const PointCloud& cloud, double fraction, unsigned seed,
                             InterpolationMethod m) {
    return leaveOutCheck(cloud, fraction, seed, std::vector<InterpolationMethod>{m}).front();
}

std::vector<LeaveOutResult> leaveOutCheck(const PointCloud& cloud, double fraction, unsigned seed,
                                          const std::vector<InterpolationMethod>& methods) {
    const std::vector<std::size_t> out = leaveOutSelection(cloud.size(), fraction, seed);
    std::vector<bool> withheld(cloud.size(), false);
    for (std::size_t i : out) withheld[i] = true;
    PointCloud rest;
    rest.crs = cloud.crs;
    for (std::size_t i = 0; i < cloud.size(); ++i)
        if (!withheld[i]) {
            rest.x.push_back(cloud.x[i]);
            rest.y.push_back(cloud.y[i]);
            rest.z.push_back(cloud.z[i]);
        }
    const SurfaceInterpolator surface(rest);
    std::vector<LeaveOutResult> results;
    for (InterpolationMethod m : methods) {
        LeaveOutResult r;
        double sum2 = 0;
        for (std::size_t i : out) {
            if (auto v = surface.at(cloud.x[i], cloud.y[i], m)) {
                const double e = *v - cloud.z[i];
                sum2 += e * e;
                r.maxAbs = std::max(r.maxAbs, std::abs(e));
                ++r.withheld;
            }
        }
        r.rmse = r.withheld ? std::sqrt(sum2 / static_cast<double>(r.withheld)) : 0.0;
        results.push_back(r);
    }
    return results;
}

}  // namespace sabo
