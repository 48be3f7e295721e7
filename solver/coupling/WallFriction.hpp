#pragma once
// Coulomb friction of a fluid particle on a rigid wall (PHYSICS.md 5: "friction Coulomb
// mu"): |F_t| <= mu N against the tangential slip velocity, N the wall's whole normal push
// on the particle. With mirror-image walls (MirrorWall.hpp) most of that push is the
// images' pressure, not the penalty spring, which only acts inside r_c: a coefficient
// applied to the penalty alone gave the Yohutagawa slurry an effective basal friction of
// about 0.08 for mu = 0.25 (probes' terrain force, L0 2 m). Capped at the force that
// stops the slip within one step (m |v_t| / dt) so it never reverses it.
#include "solver/core/Vec3.hpp"

#include <algorithm>

namespace sabo::solver::wall_friction {

// vRel: particle velocity relative to the wall; n: the wall's unit normal towards the
// particle; normalPush: the wall force on the particle along n (N, <= 0 gives nothing).
inline Vec3 coulomb(const Vec3& vRel, const Vec3& n, double normalPush, double m, double dt, double mu) {
    if (mu <= 0.0 || normalPush <= 0.0) return Vec3::Zero();
    const Vec3 vt = vRel - vRel.dot(n) * n;
    const double vtn = vt.norm();
    if (vtn == 0.0) return Vec3::Zero();
    return -std::min(mu * normalPush, m * vtn / dt) * (vt / vtn);
}

}  // namespace sabo::solver::wall_friction
