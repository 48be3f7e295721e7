#pragma once
// Rolling resistance with a constant limiting torque (docs/physics.md section 3):
//   |M_r| <= mu_r R_eff F_n,  opposing the relative rotation w_rel = w_k - w_l,
//   R_eff = R_k R_l / (R_k + R_l) (R for a wall).
// Reached through an elastic-plastic spring-dashpot, model C ("EPSD") of Ai, Chen, Rotter &
// Ooi 2011, Powder Technology 206, 269-282, eqs. 13-17:
//   M_k <- M_k - k_r w_rel dt,  k_r = 2.25 K_n mu_r^2 R_eff^2,  |M_k| capped at mu_r R_eff F_n,
//   M_r = M_k - C_r w_rel (C_r = 2 zeta sqrt(I_eff k_r)) below the cap, M_r = M_k at it.
// While a grain rolls the spring sits at the cap, so M_r is the constant torque
// -mu_r R_eff F_n w_rel/|w_rel| of docs/physics.md; at rest the spring holds it still. The pure
// constant torque (Ai's model A) has no equilibrium at w_rel = 0: its sign flips every step
// and a poured heap never comes to rest, as Ai et al. report.
#include <algorithm>

#include "solver/core/Vec3.hpp"

namespace sabo::solver::dem {

struct RollingState {
    Vec3 torque;  // on k, N m
    Vec3 spring;  // updated elastic rolling torque M_k, stored for k
};

inline RollingState rollingTorque(const Vec3& spring, const Vec3& wRelDrift, const Vec3& wRelNow, double dt,
                                  double kn, double muR, double rEff, double fn, double iEff, double zeta) {
    if (muR == 0.0) return {Vec3::Zero(), Vec3::Zero()};
    const double kr = 2.25 * kn * muR * muR * rEff * rEff;
    Vec3 mk = spring - kr * dt * wRelDrift;
    const double cap = muR * rEff * std::max(fn, 0.0), len = mk.norm();
    if (len >= cap) {
        if (len > 0.0) mk *= cap / len;
        return {mk, mk};
    }
    const double cr = 2.0 * zeta * std::sqrt(iEff * kr);
    return {mk - cr * wRelNow, mk};
}

}  // namespace sabo::solver::dem
