#include "solver/fem/RigidSurface.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <limits>
#include <map>

#include "solver/fem/ClosestPoint.hpp"
#include "terrain/Error.hpp"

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
    area_.resize(nt);
    maxEdge_.resize(nt);
    Vec3 lo = Vec3::Constant(std::numeric_limits<double>::max()), hi = -lo;
    for (std::size_t t = 0; t < nt; ++t) {
        const auto& tri = mesh_.triangles[t];
        const Vec3 &a = mesh_.nodes[tri[0]], &b = mesh_.nodes[tri[1]], &c = mesh_.nodes[tri[2]];
        const Vec3 n = (b - a).cross(c - a), normal = n.normalized(), centre = (a + b + c) / 3.0;
        const double reach = std::max({(a - centre).norm(), (b - centre).norm(), (c - centre).norm()});
        bound_[t] = {normal, normal.dot(a), centre,
                     std::nextafter(static_cast<float>(reach), std::numeric_limits<float>::infinity()), mesh_.part[t]};
        area_[t] = 0.5 * n.norm();
        maxEdge_[t] = std::max({(b - a).norm(), (c - b).norm(), (a - c).norm()});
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
    const auto& tri = mesh_.triangles[t];
    const ClosestPoint cp = closestPointOnTriangle(p, mesh_.nodes[tri[0]], mesh_.nodes[tri[1]], mesh_.nodes[tri[2]]);
    const Vec3 d = p - cp.point;
    const double dist = d.norm();
    if (!(dist < radius)) return false;
    out.triangle = t;
    out.part = mesh_.part[t];
    const Vec3* pseudo = &bound_[t].normal;
    switch (cp.feature) {
        case TriangleFeature::Face: break;
        case TriangleFeature::EdgeAB: pseudo = &edgeNormal_[3 * t]; break;
        case TriangleFeature::EdgeBC: pseudo = &edgeNormal_[3 * t + 1]; break;
        case TriangleFeature::EdgeCA: pseudo = &edgeNormal_[3 * t + 2]; break;
        case TriangleFeature::VertexA: pseudo = &vertexNormal_[tri[0]]; break;
        case TriangleFeature::VertexB: pseudo = &vertexNormal_[tri[1]]; break;
        case TriangleFeature::VertexC: pseudo = &vertexNormal_[tri[2]]; break;
    }
    const bool behind = d.dot(*pseudo) < 0.0;
    out.distance = behind ? -dist : dist;
    if (dist > 0.0)
        out.normal = behind ? Vec3(-d / dist) : Vec3(d / dist);
    else
        out.normal = pseudo->normalized();
    return true;
}

void RigidSurface::buildPseudoNormals() {
    const std::size_t nt = mesh_.triangles.size();
    vertexNormal_.assign(mesh_.nodes.size(), Vec3::Zero());
    std::map<std::pair<int, int>, Vec3> edgeSum;
    auto key = [](int u, int v) { return std::make_pair(std::min(u, v), std::max(u, v)); };
    for (std::size_t t = 0; t < nt; ++t) {
        const auto& tri = mesh_.triangles[t];
        for (int k = 0; k < 3; ++k) {
            const int u = tri[k], v = tri[(k + 1) % 3], w = tri[(k + 2) % 3];
            // try_emplace with an explicit zero: a default-constructed Eigen vector is
            // uninitialised, and garbage here flips the sign of edge contacts.
            edgeSum.try_emplace(key(u, v), Vec3::Zero()).first->second += bound_[t].normal;
            const Vec3 e1 = (mesh_.nodes[v] - mesh_.nodes[u]).normalized();
            const Vec3 e2 = (mesh_.nodes[w] - mesh_.nodes[u]).normalized();
            vertexNormal_[u] += std::acos(std::clamp(e1.dot(e2), -1.0, 1.0)) * bound_[t].normal;
        }
    }
    edgeNormal_.resize(3 * nt);
    for (std::size_t t = 0; t < nt; ++t) {
        const auto& tri = mesh_.triangles[t];
        for (int k = 0; k < 3; ++k) edgeNormal_[3 * t + k] = edgeSum[key(tri[k], tri[(k + 1) % 3])];
    }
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
