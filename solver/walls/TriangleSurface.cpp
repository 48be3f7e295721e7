#include "solver/walls/TriangleSurface.hpp"

#include <fmt/format.h>

#include "core/Error.hpp"

namespace sabo::solver {

void TriangleSurface::validate(const std::string& where) const {
    if (part.size() != triangles.size())
        throw InputError(fmt::format("{}: {} triangles but {} part ids (need one per triangle)", where,
                                     triangles.size(), part.size()));
    const int nn = static_cast<int>(nodes.size());
    for (std::size_t t = 0; t < triangles.size(); ++t) {
        for (int k : triangles[t])
            if (k < 0 || k >= nn)
                throw InputError(fmt::format("{}: triangle {} refers to node {} (valid 0..{})", where, t, k, nn - 1));
        if (part[t] < 0 || part[t] >= static_cast<int>(partNames.size()))
            throw InputError(fmt::format("{}: triangle {} has part id {} but only {} part names", where, t,
                                         part[t], partNames.size()));
        const auto& tri = triangles[t];
        const Vec3 n = (nodes[tri[1]] - nodes[tri[0]]).cross(nodes[tri[2]] - nodes[tri[0]]);
        if (!(n.norm() > 0.0))
            throw InputError(fmt::format("{}: triangle {} is degenerate (zero area)", where, t));
    }
    for (const Vec3& p : nodes)
        if (!p.allFinite()) throw InputError(fmt::format("{}: a node has a non-finite coordinate", where));
}

namespace {
// Adds the quad a-b-c-d (counter-clockwise seen from the side its normal points to).
void addQuad(TriangleSurface& s, const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d, int partId) {
    const int i = static_cast<int>(s.nodes.size());
    s.nodes.insert(s.nodes.end(), {a, b, c, d});
    s.triangles.push_back({i, i + 1, i + 2});
    s.triangles.push_back({i, i + 2, i + 3});
    s.part.insert(s.part.end(), {partId, partId});
}
}  // namespace

TriangleSurface openBox(const Vec3& lo, const Vec3& hi, int dim, const std::string& prefix) {
    TriangleSurface s;
    const double x0 = lo.x(), y0 = lo.y(), z0 = lo.z(), x1 = hi.x(), y1 = hi.y(), z1 = hi.z();
    s.partNames = {prefix + "floor", prefix + "x-", prefix + "x+"};
    addQuad(s, {x0, y0, z0}, {x1, y0, z0}, {x1, y1, z0}, {x0, y1, z0}, 0);  // normal +z
    addQuad(s, {x0, y0, z0}, {x0, y1, z0}, {x0, y1, z1}, {x0, y0, z1}, 1);  // normal +x
    addQuad(s, {x1, y0, z0}, {x1, y0, z1}, {x1, y1, z1}, {x1, y1, z0}, 2);  // normal -x
    if (dim == 3) {
        s.partNames.push_back(prefix + "y-");
        s.partNames.push_back(prefix + "y+");
        addQuad(s, {x0, y0, z0}, {x0, y0, z1}, {x1, y0, z1}, {x1, y0, z0}, 3);  // normal +y
        addQuad(s, {x0, y1, z0}, {x1, y1, z0}, {x1, y1, z1}, {x0, y1, z1}, 4);  // normal -y
    }
    return s;
}

TriangleSurface solidBox(const Vec3& lo, const Vec3& hi, const std::string& name) {
    TriangleSurface s;
    const double x0 = lo.x(), y0 = lo.y(), z0 = lo.z(), x1 = hi.x(), y1 = hi.y(), z1 = hi.z();
    s.partNames = {name};
    addQuad(s, {x0, y0, z0}, {x0, y1, z0}, {x1, y1, z0}, {x1, y0, z0}, 0);  // bottom, normal -z
    addQuad(s, {x0, y0, z1}, {x1, y0, z1}, {x1, y1, z1}, {x0, y1, z1}, 0);  // top, +z
    addQuad(s, {x0, y0, z0}, {x0, y0, z1}, {x0, y1, z1}, {x0, y1, z0}, 0);  // -x
    addQuad(s, {x1, y0, z0}, {x1, y1, z0}, {x1, y1, z1}, {x1, y0, z1}, 0);  // +x
    addQuad(s, {x0, y0, z0}, {x1, y0, z0}, {x1, y0, z1}, {x0, y0, z1}, 0);  // -y
    addQuad(s, {x0, y1, z0}, {x0, y1, z1}, {x1, y1, z1}, {x1, y1, z0}, 0);  // +y
    return s;
}

}  // namespace sabo::solver
