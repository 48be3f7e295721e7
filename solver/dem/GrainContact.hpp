#pragma once
// One grain-grain or grain-wall contact: kinematics plus the three contact laws
// (NormalContact, TangentialContact, RollingResistance). A pure function of the pair state,
// called by DemStepper's pair loops; a wall is a partner of infinite mass at rest (R_l = 0).
// Evaluated from either side of a pair it returns bit-for-bit opposite forces (every
// expression is symmetric or antisymmetric in k, l), so grain momentum is conserved.
#include "solver/core/Vec3.hpp"
#include "solver/dem/NormalContact.hpp"
#include "solver/dem/RollingResistance.hpp"
#include "solver/dem/TangentialContact.hpp"

namespace sabo::solver::dem {

struct ContactCoefficients {
    double kn, etan;     // normal stiffness N/m, damping N s/m
    double ks, etas;     // tangential
    double mu, muR;      // Coulomb and rolling friction
    double rEff, iEff;   // rolling lever m, effective inertia kg m^2
    double zetaR;        // rolling damping, fraction of critical
};

// Velocities of the pair at one instant (l at rest for a wall).
struct PairVelocities {
    Vec3 vRel;           // v_k - v_l
    Vec3 wk, wl;         // angular velocities
};

struct ContactKinematics {
    Vec3 n;              // unit, from k towards l (towards the wall)
    double overlap;      // delta_n > 0, m
    double rk, rl;       // lever arms (rl = 0 for a wall)
    // Leapfrog evaluates forces at the end of a drift, where the velocity is not known yet:
    // `drift` holds the mid-step velocities that moved the grains (the tangential spring
    // grows by exactly this displacement), `now` the velocities predicted at the force
    // time, v + h/2 a_old, which the dashpots and rolling resistance use. Damping with the
    // mid-step velocity instead lags by h/2 and under-predicts the restitution coefficient e
    // (tests/solver/test_dem_contacts.cpp checks e against the model's).
    PairVelocities drift, now;
};

// What a contact remembers between steps (ContactHistory), for grain k.
struct ContactSprings {
    Vec3 tangential = Vec3::Zero();  // xi_t, m
    Vec3 rolling = Vec3::Zero();     // elastic rolling torque M_k, N m
};

struct ContactResult {
    Vec3 force;              // on k
    Vec3 torque;             // on k
    ContactSprings springs;  // updated, stored for k
    double fn;               // normal force magnitude (> 0 repulsive)
};

inline ContactResult evaluateContact(const ContactKinematics& c, const ContactCoefficients& k,
                                     const ContactSprings& springs, double dt) {
    // v_c = v_k - v_l + (R_k w_k + R_l w_l) x n  (docs/physics.md 3)
    const auto contactVelocity = [&](const PairVelocities& u) {
        return Vec3(u.vRel + (c.rk * u.wk + c.rl * u.wl).cross(c.n));
    };
    const Vec3 vc = contactVelocity(c.now), vcDrift = contactVelocity(c.drift);
    const double vn = vc.dot(c.n);
    const Vec3 vct = vc - vn * c.n, vctDrift = vcDrift - vcDrift.dot(c.n) * c.n;
    const double fn = normalForce(k.kn, k.etan, c.overlap, vn);
    const TangentialState t = tangentialForce(springs.tangential, c.n, vctDrift, vct, dt, k.ks, k.etas, k.mu, fn);
    const RollingState r = rollingTorque(springs.rolling, c.drift.wk - c.drift.wl, c.now.wk - c.now.wl, dt, k.kn,
                                         k.muR, k.rEff, fn, k.iEff, k.zetaR);
    return {-fn * c.n + t.force, c.rk * c.n.cross(t.force) + r.torque, {t.spring, r.spring}, fn};
}

}  // namespace sabo::solver::dem
