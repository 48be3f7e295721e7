#include "pipeline/rigid/RigidParts.hpp"

#include <algorithm>
#include <cmath>
#include <set>

#include <fmt/format.h>

#include "pipeline/rigid/Surfaces.hpp"

namespace sabo {

using solver::Vec3;

namespace case_values {

Vec3 vec(const CaseFile& cf, const std::string& key) {
    const auto v = cf.numbers(key);
    return {v[0], v[1], v[2]};
}

std::string text(const Vec3& v) { return fmt::format("[{}, {}, {}]", v.x(), v.y(), v.z()); }

}  // namespace case_values

using case_values::text;
using case_values::vec;

std::vector<RigidPart> readRigidParts(const CaseFile& cf, int dim, double L0) {
    std::vector<RigidPart> out;
    std::set<std::string> names;
    for (std::size_t i = 0; i < cf.count("rigid"); ++i) {
        RigidPart r;
        r.key = fmt::format("rigid[{}]", i);
        r.name = cf.string(r.key + ".name");
        r.type = cf.string(r.key + ".type");
        if (!names.insert(r.name).second)
            bad(cf, r.key + ".name", '"' + r.name + '"', "a rigid part of that name exists already");
        const std::string why = fmt::format("type = \"{}\" needs it", r.type);
        if (r.type == "open_tank" || r.type == "box") {
            requireKey(cf, r.key + ".min", why);
            requireKey(cf, r.key + ".max", why);
            Vec3 lo = vec(cf, r.key + ".min"), hi = vec(cf, r.key + ".max");
            if (dim == 2) lo.y() = -L0, hi.y() = L0;  // plane walls span the particle plane y = 0
            for (int k = 0; k < 3; ++k)
                if (!(hi[k] > lo[k]))
                    bad(cf, r.key + ".max", text(vec(cf, r.key + ".max")),
                        fmt::format("must exceed {}.min in {}", r.key, "xyz"[k]));
            if (r.type == "open_tank") {
                r.surface = solver::openBox(lo, hi, dim, r.name + ".");
                r.forbidden = [lo, hi, dim](const Vec3& x) {
                    return x.x() < lo.x() || x.x() > hi.x() || x.z() < lo.z() ||
                           (dim == 3 && (x.y() < lo.y() || x.y() > hi.y()));
                };
            } else {
                r.surface = closedBox(lo, hi, dim, r.name);
                r.forbidden = [lo, hi, dim](const Vec3& x) {
                    return x.x() > lo.x() && x.x() < hi.x() && x.z() > lo.z() && x.z() < hi.z() &&
                           (dim == 2 || (x.y() > lo.y() && x.y() < hi.y()));
                };
            }
        } else if (r.type == "cylinder" || r.type == "drum") {
            for (const char* k : {".center", ".radius", ".height"}) requireKey(cf, r.key + k, why);
            const char axis = cf.string(r.key + ".axis")[0];
            if (dim == 2 && axis != 'y')
                bad(cf, r.key + ".axis", fmt::format("\"{}\"", axis), "a 2D (x-z plane) run needs axis = \"y\"");
            Vec3 base = vec(cf, r.key + ".center");
            const double radius = cf.number(r.key + ".radius");
            double height = cf.number(r.key + ".height");
            if (dim == 2) base.y() = -L0, height = 2 * L0;
            // Facets about L0 long: the polygon then deviates from the circle by < L0/8.
            const int segments = std::max(12, int(std::ceil(2 * 3.141592653589793 * radius / L0)));
            r.surface = closedCylinder(base, axis, radius, height, segments, dim, r.name);
            const int k = axis == 'x' ? 0 : axis == 'y' ? 1 : 2;
            const bool drum = r.type == "drum";
            if (drum)  // the inside is the particles' side: turn the normals inwards
                for (auto& t : r.surface.triangles) std::swap(t[1], t[2]);
            r.forbidden = [base, radius, height, k, dim, drum](const Vec3& x) {
                Vec3 d = x - base;
                const double along = d[k];
                d[k] = 0.0;
                const bool inside = d.norm() < radius && (dim == 2 || (along > 0 && along < height));
                return drum ? !inside : inside;
            };
            r.clipsBlocks = drum;
            const Vec3 omega = vec(cf, r.key + ".angular_velocity");
            if (omega.squaredNorm() > 0.0) {
                if (std::abs(omega.dot(Vec3::Unit(k))) < omega.norm() * (1 - 1e-12))
                    bad(cf, r.key + ".angular_velocity", text(omega),
                        fmt::format("must lie along the part's axis ({}): only a spin about its own axis leaves the "
                                    "surface in place",
                                    axis));
                r.surface.spinCenter = base;
                r.surface.spinOmega = omega;
            }
        } else {  // mesh
            requireKey(cf, r.key + ".file", why);
            requireKey(cf, r.key + ".group", why);
            r.surface = meshGroup(cf.path(r.key + ".file"), cf.string(r.key + ".group"), r.name,
                                  cf.where(r.key + ".file"));
        }
        if (!r.clipsBlocks && r.type != "cylinder" && vec(cf, r.key + ".angular_velocity").squaredNorm() > 0.0)
            bad(cf, r.key + ".angular_velocity", text(vec(cf, r.key + ".angular_velocity")),
                fmt::format("only a cylinder or drum can spin (this part is a {})", r.type));
        out.push_back(std::move(r));
    }
    return out;
}


std::vector<RigidPart> readRigidParts(const CaseFile& cf) {
    requireKey(cf, "simulate.particle_spacing", "the rigid parts' geometry depends on the particle spacing L0, m");
    return readRigidParts(cf, static_cast<int>(cf.integer("simulate.dimension")), cf.number("simulate.particle_spacing"));
}

}  // namespace sabo
