#include "solver/coupling/SurfaceContact.hpp"

#include <algorithm>
#include <cmath>

namespace sabo::solver::surface_contact {

double stiffness(const RigidSurface& s, int t, const Slave& p, double dt, const ContactParams& c) {
    const double segment = c.penalty_alpha * p.bulkModulus * s.triangleArea(t) / s.triangleMaxEdge(t);
    const double soft = c.sofscl * p.m / (dt * dt);
    return std::max(segment, soft);
}

Vec3 force(const RigidSurface& s, const SurfaceHit& hit, const Slave& p, double dt, const ContactParams& c) {
    const double gap = hit.distance - p.radius;
    if (gap >= 0.0) return Vec3::Zero();
    const double k = stiffness(s, hit.triangle, p, dt, c);
    const double eta = 2.0 * c.damping_ratio * std::sqrt(p.m * k);
    const double vn = p.v.dot(hit.normal);
    const double fn = std::max(0.0, -k * gap - eta * vn);
    Vec3 f = fn * hit.normal;
    if (c.friction > 0.0 && fn > 0.0) {
        const Vec3 vt = p.v - vn * hit.normal;
        const double vtn = vt.norm();
        if (vtn > 0.0) f -= std::min(c.friction * fn, p.m * vtn / dt) * (vt / vtn);
    }
    return f;
}

}  // namespace sabo::solver::surface_contact
