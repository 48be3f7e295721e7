#pragma once
// Incremental tangential spring with Coulomb slip (Cundall & Strack 1979; the rotation
// of the stored spring into the current tangent plane and the slip rescaling follow
// Luding 2008, "Cohesive, frictional powders", Granular Matter 10; docs/physics.md section 3).
//   xi_t <- xi_t projected on the tangent plane (length kept) + v_ct,drift dt
//   F_t = -K_s xi_t - eta_s v_ct;  (v_ct,drift: the velocity that moved the grains over dt,
//   v_ct: the one at the force time; see GrainContact.hpp)  if |F_t| > mu F_n: F_t scaled to mu F_n and
//   xi_t = -(F_t + eta_s v_ct) / K_s, so the spring holds exactly the slip force.
#include <algorithm>

#include "solver/core/Vec3.hpp"

namespace sabo::solver::dem {

struct TangentialState {
    Vec3 force;   // on k, N
    Vec3 spring;  // updated xi_t, m
};

inline TangentialState tangentialForce(const Vec3& spring, const Vec3& n, const Vec3& vctDrift, const Vec3& vct,
                                       double dt, double ks, double etas, double mu, double fn) {
    Vec3 xi = spring - spring.dot(n) * n;
    const double len = spring.norm(), lenT = xi.norm();
    if (lenT > 0.0) xi *= len / lenT;
    xi += vctDrift * dt;
    Vec3 ft = -ks * xi - etas * vct;
    const double cap = mu * std::max(fn, 0.0), ftn = ft.norm();
    if (ftn > cap) {
        ft *= cap / ftn;
        xi = ks > 0.0 ? Vec3(-(ft + etas * vct) / ks) : Vec3::Zero();
    }
    return {ft, xi};
}

}  // namespace sabo::solver::dem
