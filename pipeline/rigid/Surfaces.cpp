#include "pipeline/rigid/Surfaces.hpp"

#include <cmath>
#include <numbers>

#include <fmt/format.h>

#include "mesh/SurfaceMesh.hpp"
#include "core/Error.hpp"

namespace sabo {

using solver::TriangleSurface;
using solver::Vec3;

namespace {

// Appends triangle a-b-c, ordered so that its normal points along `outward`.
void addFacing(TriangleSurface& s, const Vec3& a, Vec3 b, Vec3 c, const Vec3& outward) {
    if ((b - a).cross(c - a).dot(outward) < 0.0) std::swap(b, c);
    const int i = static_cast<int>(s.nodes.size());
    s.nodes.insert(s.nodes.end(), {a, b, c});
    s.triangles.push_back({i, i + 1, i + 2});
    s.part.push_back(0);
}

void addQuadFacing(TriangleSurface& s, const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d,
                   const Vec3& outward) {
    addFacing(s, a, b, c, outward);
    addFacing(s, a, c, d, outward);
}

}  // namespace

TriangleSurface closedBox(const Vec3& lo, const Vec3& hi, int dim, const std::string& name) {
    TriangleSurface s;
    s.partNames = {name};
    const double x0 = lo.x(), y0 = lo.y(), z0 = lo.z(), x1 = hi.x(), y1 = hi.y(), z1 = hi.z();
    addQuadFacing(s, {x0, y0, z0}, {x1, y0, z0}, {x1, y1, z0}, {x0, y1, z0}, {0, 0, -1});
    addQuadFacing(s, {x0, y0, z1}, {x1, y0, z1}, {x1, y1, z1}, {x0, y1, z1}, {0, 0, 1});
    addQuadFacing(s, {x0, y0, z0}, {x0, y1, z0}, {x0, y1, z1}, {x0, y0, z1}, {-1, 0, 0});
    addQuadFacing(s, {x1, y0, z0}, {x1, y1, z0}, {x1, y1, z1}, {x1, y0, z1}, {1, 0, 0});
    if (dim == 3) {
        addQuadFacing(s, {x0, y0, z0}, {x1, y0, z0}, {x1, y0, z1}, {x0, y0, z1}, {0, -1, 0});
        addQuadFacing(s, {x0, y1, z0}, {x1, y1, z0}, {x1, y1, z1}, {x0, y1, z1}, {0, 1, 0});
    }
    return s;
}

TriangleSurface closedCylinder(const Vec3& base, char axis, double radius, double height, int segments, int dim,
                               const std::string& name) {
    const int k = axis == 'x' ? 0 : axis == 'y' ? 1 : 2;
    Vec3 w = Vec3::Zero();
    w[k] = 1.0;
    const Vec3 u = Vec3::Unit((k + 1) % 3), v = Vec3::Unit((k + 2) % 3);
    TriangleSurface s;
    s.partNames = {name};
    const Vec3 top = base + height * w;
    auto ring = [&](int j, const Vec3& c) {
        const double t = 2.0 * std::numbers::pi * j / segments;
        return Vec3(c + radius * (std::cos(t) * u + std::sin(t) * v));
    };
    for (int j = 0; j < segments; ++j) {
        const Vec3 a = ring(j, base), b = ring(j + 1, base), c = ring(j + 1, top), d = ring(j, top);
        const Vec3 radial = 0.5 * (a + b) - base;
        addQuadFacing(s, a, b, c, d, radial - radial.dot(w) * w);
        if (dim == 3) {
            addFacing(s, base, a, b, -w);
            addFacing(s, top, d, c, w);
        }
    }
    return s;
}

TriangleSurface meshPart(const mesh::SurfaceMesh& m, int part, const std::string& name, const std::string& where) {
    const mesh::SurfaceMesh one = m.extractPart(part);
    TriangleSurface s;
    s.partNames = {name};
    for (const auto& n : one.nodes) s.nodes.emplace_back(n[0], n[1], n[2]);
    s.triangles = one.triangles;
    s.part.assign(one.triangles.size(), 0);
    s.validate(where);
    return s;
}

TriangleSurface meshGroup(const std::filesystem::path& file, const std::string& group, const std::string& name,
                          const std::string& where) {
    if (!std::filesystem::is_regular_file(file))
        throw InputError(fmt::format("{} = \"{}\": mesh file not found (run `pipeline build-terrain` first?)", where,
                                     file.string()));
    const mesh::SurfaceMesh m = mesh::readMsh(file);
    const int part = m.partIndex(group);
    if (part < 0) {
        std::string have;
        for (const auto& p : m.partNames) have += (have.empty() ? "" : ", ") + p;
        throw InputError(fmt::format("{}: {} has no physical group '{}' (it has: {})", where, file.string(), group,
                                     have.empty() ? "none" : have));
    }
    return meshPart(m, part, name, where);
}

}  // namespace sabo
