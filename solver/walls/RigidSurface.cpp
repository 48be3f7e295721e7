#include "solver/walls/RigidSurface.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <limits>

#include "solver/walls/ClosestPoint.hpp"
#include "core/Error.hpp"

namespace sabo::solver {

namespace {
constexpr std::int64_t maxBins = 8'000'000;
}

RigidSurface::RigidSurface(TriangleSurface surface, double queryRadius, const std::string& where)
    : mesh_(std::move(surface)), radius_(queryRadius) {
    mesh_.validate(where);
    if (!(queryRadius > 0.0)) throw InputError(fmt::format("{}: query radius must be > 0", where));
    const std::size_t nt = mesh_.triangles.size();
    bound_.resize(nt);
    corner_.resize(nt);
    area_.resize(nt);
    maxEdge_.resize(nt);
    Vec3 lo = Vec3::Constant(std::numeric_limits<double>::max()), hi = -lo;
    for (std::size_t t = 0; t < nt; ++t) {
        const auto& tri = mesh_.triangles[t];
        const Vec3 &a = mesh_.nodes[tri[0]], &b = mesh_.nodes[tri[1]], &c = mesh_.nodes[tri[2]];
        corner_[t] = {a, b, c};
        const Vec3 n = (b - a).cross(c - a), normal = n.normalized(), centre = (a + b + c) / 3.0;
        const double reach = std::max({(a - centre).norm(), (b - centre).norm(), (c - centre).norm()});
        bound_[t] = {normal, normal.dot(a), centre,
                     std::nextafter(static_cast<float>(reach), std::numeric_limits<float>::infinity()), mesh_.part[t]};
        area_[t] = 0.5 * n.norm();
        maxEdge_[t] = std::max({(b - a).norm(), (c - b).norm(), (a - c).norm()});
        maxSegment_ = std::max(maxSegment_, segment(int(t)));
        lo = lo.cwiseMin(a).cwiseMin(b).cwiseMin(c);
        hi = hi.cwiseMax(a).cwiseMax(b).cwiseMax(c);
    }
    if (nt == 0) lo = hi = Vec3::Zero();
    buildPseudoNormals();
    lo.array() -= queryRadius;
    hi.array() += queryRadius;
    origin_ = lo;
    // Bin edge: the query radius, coarsened if the surface is large, to bound memory.
    const Vec3 ext = hi - lo;
    bin_ = std::max(queryRadius, std::cbrt(ext.prod() / double(maxBins)));
    auto cells = [&](double e) { return std::max<std::int64_t>(1, std::int64_t(std::ceil(e / bin_))); };
    while (cells(ext.x()) * cells(ext.y()) * cells(ext.z()) > maxBins) bin_ *= 1.25;
    nx_ = int(cells(ext.x())), ny_ = int(cells(ext.y())), nz_ = int(cells(ext.z()));

    // Two passes (count, fill) over the bins each grown triangle box overlaps.
    auto range = [&](int t, auto&& visit) {
        const auto& tri = mesh_.triangles[t];
        Vec3 tlo = mesh_.nodes[tri[0]].cwiseMin(mesh_.nodes[tri[1]]).cwiseMin(mesh_.nodes[tri[2]]);
        Vec3 thi = mesh_.nodes[tri[0]].cwiseMax(mesh_.nodes[tri[1]]).cwiseMax(mesh_.nodes[tri[2]]);
        tlo.array() -= queryRadius;
        thi.array() += queryRadius;
        auto idx = [&](double v, double o, int n) { return std::clamp(int(std::floor((v - o) / bin_)), 0, n - 1); };
        for (int z = idx(tlo.z(), lo.z(), nz_); z <= idx(thi.z(), lo.z(), nz_); ++z)
            for (int y = idx(tlo.y(), lo.y(), ny_); y <= idx(thi.y(), lo.y(), ny_); ++y)
                for (int x = idx(tlo.x(), lo.x(), nx_); x <= idx(thi.x(), lo.x(), nx_); ++x)
                    visit((std::int64_t(z) * ny_ + y) * nx_ + x);
    };
    binStart_.assign(std::size_t(nx_) * ny_ * nz_ + 1, 0);
    for (std::size_t t = 0; t < nt; ++t) range(int(t), [&](std::int64_t b) { ++binStart_[b + 1]; });
    for (std::size_t b = 1; b < binStart_.size(); ++b) binStart_[b] += binStart_[b - 1];
    binTris_.resize(binStart_.back());
    std::vector<std::uint32_t> cursor(binStart_.begin(), binStart_.end() - 1);
    for (std::size_t t = 0; t < nt; ++t) range(int(t), [&](std::int64_t b) { binTris_[cursor[b]++] = std::uint32_t(t); });
}

std::int64_t RigidSurface::binOf(const Vec3& p) const {
    const Vec3 q = (p - origin_) / bin_;
    const double fx = std::floor(q.x()), fy = std::floor(q.y()), fz = std::floor(q.z());
    if (fx < 0 || fy < 0 || fz < 0 || fx >= nx_ || fy >= ny_ || fz >= nz_ || !q.allFinite()) return -1;
    return (std::int64_t(fz) * ny_ + std::int64_t(fy)) * nx_ + std::int64_t(fx);
}

bool RigidSurface::hitTriangle(const Vec3& p, int t, double radius, SurfaceHit& out) const {
    const Corners& k = corner_[t];
    const ClosestPoint cp = closestPointOnTriangle(p, k.a, k.b, k.c);
    const Vec3 d = p - cp.point;
    const double d2 = d.squaredNorm();
    if (!(d2 <= radius * radius * (1.0 + 1e-12))) return false;  // out of reach, without the sqrt
    const double dist = std::sqrt(d2);
    if (!(dist < radius)) return false;
    const auto& tri = mesh_.triangles[t];
    out.triangle = t;
    out.part = mesh_.part[t];
    const Vec3* pseudo = &bound_[t].normal;
    bool rim = false;  // the closest feature lies on the open rim of the surface
    switch (cp.feature) {
        case TriangleFeature::Face: break;
        case TriangleFeature::EdgeAB: pseudo = &edgeNormal_[3 * t], rim = edgeOnRim_[3 * t]; break;
        case TriangleFeature::EdgeBC: pseudo = &edgeNormal_[3 * t + 1], rim = edgeOnRim_[3 * t + 1]; break;
        case TriangleFeature::EdgeCA: pseudo = &edgeNormal_[3 * t + 2], rim = edgeOnRim_[3 * t + 2]; break;
        case TriangleFeature::VertexA: pseudo = &vertexNormal_[tri[0]], rim = nodeOnRim_[tri[0]]; break;
        case TriangleFeature::VertexB: pseudo = &vertexNormal_[tri[1]], rim = nodeOnRim_[tri[1]]; break;
        case TriangleFeature::VertexC: pseudo = &vertexNormal_[tri[2]], rim = nodeOnRim_[tri[2]]; break;
    }
    // A point whose closest feature is on the model's edge lies beyond the terrain, which
    // has no inside there: never behind it. (The pseudo-normal test calls a point beyond
    // the terrain's edge and below its plane penetrated, as deep as its distance from the
    // edge, and the penalty would throw the particles that leave over the edge back at
    // speeds far beyond the flow's.) A container's wall tops keep the test: water running up a
    // wall above its top is held in, and once outside a one-sided wall it would be thrown
    // back through it (V5's open tank).
    const bool behind = !rim && d.dot(*pseudo) < 0.0;
    out.distance = behind ? -dist : dist;
    if (dist > 0.0)
        out.normal = behind ? Vec3(-d / dist) : Vec3(d / dist);
    else
        out.normal = pseudo->normalized();
    return true;
}

// Edge pseudo-normals pair each triangle edge with its twin through a sort of the edge
// keys (a std::map of the edges costs far more on a terrain mesh); each edge's sum adds its
// faces' normals in ascending triangle order, as a map would.
void RigidSurface::buildPseudoNormals() {
    const std::size_t nt = mesh_.triangles.size();
    vertexNormal_.assign(mesh_.nodes.size(), Vec3::Zero());
    struct Edge {
        std::uint64_t key;   // (lower node, higher node)
        std::uint32_t slot;  // 3 t + k: edge k (ab, bc, ca) of triangle t
    };
    std::vector<Edge> edges(3 * nt);
    for (std::size_t t = 0; t < nt; ++t) {
        const auto& tri = mesh_.triangles[t];
        for (int k = 0; k < 3; ++k) {
            const int u = tri[k], v = tri[(k + 1) % 3], w = tri[(k + 2) % 3];
            const auto lo = std::uint64_t(std::min(u, v)), hi = std::uint64_t(std::max(u, v));
            edges[3 * t + k] = {lo << 32 | hi, std::uint32_t(3 * t + k)};
            const Vec3 e1 = (mesh_.nodes[v] - mesh_.nodes[u]).normalized();
            const Vec3 e2 = (mesh_.nodes[w] - mesh_.nodes[u]).normalized();
            vertexNormal_[u] += std::acos(std::clamp(e1.dot(e2), -1.0, 1.0)) * bound_[t].normal;
        }
    }
    std::sort(edges.begin(), edges.end(),
              [](const Edge& a, const Edge& b) { return a.key != b.key ? a.key < b.key : a.slot < b.slot; });
    edgeNormal_.resize(3 * nt);
    edgeOnRim_.assign(3 * nt, 0);
    nodeOnRim_.assign(mesh_.nodes.size(), 0);
    for (std::size_t first = 0; first < edges.size();) {
        std::size_t last = first;
        Vec3 sum = Vec3::Zero();
        for (; last < edges.size() && edges[last].key == edges[first].key; ++last) sum += bound_[edges[last].slot / 3].normal;
        for (std::size_t e = first; e < last; ++e) edgeNormal_[edges[e].slot] = sum;
        if (last - first == 1 && mesh_.rimIsModelEdge) {  // an edge of one triangle: the model's edge
            edgeOnRim_[edges[first].slot] = 1;
            nodeOnRim_[edges[first].key >> 32] = nodeOnRim_[edges[first].key & 0xffffffffu] = 1;
        }
        first = last;
    }
}

[[gnu::noinline]] void RigidSurface::lowerBounds2(const Vec3& p, const std::uint32_t* t, int n, double* out) const {
    const Bound* bound = bound_.data();
    const double px = p.x(), py = p.y(), pz = p.z();
#pragma omp simd
    for (int k = 0; k < n; ++k) out[k] = lowerBound2(bound[t[k]], px, py, pz);
}

std::uint32_t RigidSurface::candidatesNear(const Vec3& p, double radius, double skin, std::uint32_t* out,
                                           std::uint32_t capacity) const {
    const std::int64_t bin = binOf(p);
    if (bin < 0) return 0;
    const std::uint32_t *first = binTris_.data() + binStart_[bin], *last = binTris_.data() + binStart_[bin + 1];
    // Distances to a triangle change by at most |x - p| <= skin, so a part's hit at x, the
    // nearest of its triangles within radius, lies within D + skin of x (D: the part's
    // nearest distance at p) and thus within min(D + skin, radius) + skin of p, and its lower
    // bound at p is below that. A part with nothing within radius + skin of p has nothing
    // within radius of x. On a terrain this keeps the few triangles about the foot point
    // instead of all within radius + skin (tens of times fewer where the wall is near).
    constexpr int maxParts = 8;
    int parts[maxParts];
    double limit2[maxParts];
    int count = 0;
    const double reach = (radius + skin) * (1.0 + 1e-9) + 1e-12;  // reach2's margin
    forEachPartHitAmong(p, reach, first, last, [&](const SurfaceHit& h) {
        parts[count] = h.part;
        limit2[count++] = reach2(std::min(std::abs(h.distance) + skin, radius) + skin);
    });
    // As many parts as forEachPartHitAmong tracks: one more may be near; keep every part's.
    const bool loose = count == maxParts;
    const double inReach2 = reach2(radius + skin);
    std::uint32_t c = 0;
    for (const std::uint32_t* k = first; k != last; ++k) {
        const int t = static_cast<int>(*k);
        double within2 = inReach2;
        if (!loose) {
            int slot = 0;
            while (slot < count && parts[slot] != bound_[t].part) ++slot;
            if (slot == count) continue;
            within2 = limit2[slot];
        }
        if (!(lowerBound2(p, t) < within2)) continue;
        if (c < capacity) out[c] = std::uint32_t(t);
        ++c;
    }
    return c;
}

SurfaceHit RigidSurface::closestBruteForce(const Vec3& p, int part) const {
    SurfaceHit best;
    for (int t = 0; t < static_cast<int>(mesh_.triangles.size()); ++t) {
        if (mesh_.part[t] != part) continue;
        SurfaceHit h;
        if (!hitTriangle(p, t, std::numeric_limits<double>::infinity(), h)) continue;
        if (best.triangle < 0 || std::abs(h.distance) < std::abs(best.distance) ||
            (std::abs(h.distance) == std::abs(best.distance) && h.triangle < best.triangle))
            best = h;
    }
    return best;
}

}  // namespace sabo::solver
