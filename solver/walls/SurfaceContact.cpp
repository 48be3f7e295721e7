#include "solver/walls/SurfaceContact.hpp"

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
    return fn * hit.normal;
}

}  // namespace sabo::solver::surface_contact
