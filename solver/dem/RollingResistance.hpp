#pragma once
// Constant-torque rolling resistance (model A of Ai, Chen, Rotter & Ooi 2011, Powder
// Technology 206; PHYSICS.md section 3): M_r = -mu_r R_eff F_n w_rel / |w_rel| on k,
// w_rel = w_k - w_l, R_eff = R_k R_l / (R_k + R_l) (R for a wall). The torque is capped
// at the one that stops the relative rotation within one step, I_eff |w_rel| / dt
// (1/I_eff = 1/I_k + 1/I_l), so a resting grain does not chatter about w_rel = 0 (our choice,
// as SurfaceContact does for sliding).
#include <algorithm>

#include "solver/core/Vec3.hpp"

namespace sabo::solver::dem {

inline Vec3 rollingTorque(const Vec3& wRel, double muR, double rEff, double fn, double iEff, double dt) {
    const double wn = wRel.norm();
    if (!(wn > 0.0) || muR == 0.0) return Vec3::Zero();
    const double mag = std::min(muR * rEff * std::max(fn, 0.0), iEff * wn / dt);
    return -mag / wn * wRel;
}

}  // namespace sabo::solver::dem
