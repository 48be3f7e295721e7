#pragma once
// Coulomb friction of a fluid particle on a rigid wall (docs/physics.md 5: "friction Coulomb
// mu"): |F_t| <= mu N against the tangential slip velocity, N the wall's whole normal push
// on the particle. With mirror-image walls (MirrorWall.hpp) most of that push is the
// images' pressure, not the penalty spring, which only acts inside r_c: a coefficient
// applied to the penalty alone gives an effective basal friction far below mu. Capped at
// the force that stops the slip within one step (m |v_t| / dt) so it never reverses it.
//
// mu may weaken with the slip speed v (Lucas, Mangeney & Ampuero 2014, "Frictional
// velocity-weakening in landslides on Earth and on other planetary bodies", Nat. Commun.
// 5:3417, their eq. for mu(U)): mu(v) = mu_w + (mu_s - mu_w) / (1 + v / U_w). A fast flow
// then slides on mu_w, and what slows down (at a dam, on a flatter fan) is held by mu_s:
// the resistance grows as the flow slows, which a constant mu cannot give. U_w = inf
// keeps mu = mu_s at every speed.
#include "solver/core/SolverConfig.hpp"
#include "solver/core/Vec3.hpp"

#include <algorithm>
#include <cmath>

namespace sabo::solver::wall_friction {

// The coefficient at slip speed v >= 0 (m/s).
inline double coefficient(const ContactParams& c, double v) {
    if (!std::isfinite(c.friction_weakening_speed)) return c.friction;  // constant mu, whatever mu_w says
    return c.friction_weakened + (c.friction - c.friction_weakened) / (1.0 + v / c.friction_weakening_speed);
}

// vRel: particle velocity relative to the wall; n: the wall's unit normal towards the
// particle; normalPush: the wall force on the particle along n (N, <= 0 gives nothing).
inline Vec3 coulomb(const Vec3& vRel, const Vec3& n, double normalPush, double m, double dt,
                    const ContactParams& c) {
    if (c.friction <= 0.0 || normalPush <= 0.0) return Vec3::Zero();
    const Vec3 vt = vRel - vRel.dot(n) * n;
    const double vtn = vt.norm();
    if (vtn == 0.0) return Vec3::Zero();
    return -std::min(coefficient(c, vtn) * normalPush, m * vtn / dt) * (vt / vtn);
}

}  // namespace sabo::solver::wall_friction
