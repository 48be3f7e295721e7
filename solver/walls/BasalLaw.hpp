#pragma once
// Basal resistance of a wall part on the fluid (docs/physics.md 5b): a bed shear stress S
// from the bed's normal stress N and the slip speed u, against the slip.
//   coulomb                S = mu(u) N,  mu(u) = mu_w + (mu - mu_w) / (1 + u / U_w)
//                          (velocity weakening: Lucas, Mangeney & Ampuero 2014, Nat.
//                          Commun. 5:3417; U_w = inf: constant mu)
//   voellmy                S = mu N + rho g u^2 / xi + (1 - mu) C (1 - exp(-N / C))
//                          (Voellmy 1955; with the cohesion C as RAMMS::DEBRIS FLOW's
//                          manual writes it, Bartelt et al. 2017)
//   pore_pressure_coulomb  S = mu (N - p_b),  p_b = lambda(t) N,  lambda = lambda0 exp(-t / T)
//                          (after D-Claw, Iverson & George 2014, Proc. R. Soc. A 470:
//                          20130819: Coulomb friction on the effective normal stress; the
//                          excess pore pressure relaxes on one time scale T here instead of
//                          diffusing through the flow depth)
// The force on particle i is S times its share a_i of the bed area, so that the law does
// not depend on L0: N a_i is the wall's whole normal push on i (mirror images and penalty,
// most of it the images' pressure), and
//   a_i = V_i 2 w(d_i),  w the 1D cubic spline of support 2h (its integral over d >= 0 is 1/2)
// spreads the bed area over the particles within 2h of the wall (V_i = m_i / rho_i, d_i its
// distance): over a lattice of spacing L0 < h the shares sum to the bed area within 0.2 %.
// Coulomb's and the pore-pressure law's forces need no share (S a_i = mu N a_i).
// The force is capped at m |u| / dt, which stops the slip within one step and never
// reverses it (r.avaflow splits decelerating from accelerating forces for the same reason).
#include "solver/core/BasalLawParams.hpp"
#include "solver/core/Vec3.hpp"

#include <algorithm>
#include <cmath>

namespace sabo::solver::basal {

// Coulomb's coefficient at slip speed u >= 0 (m/s).
inline double coulombCoefficient(const BasalLaw& b, double u) {
    if (!std::isfinite(b.weakening_speed)) return b.mu;  // constant mu, whatever mu_w says
    return b.mu_weakened + (b.mu - b.mu_weakened) / (1.0 + u / b.weakening_speed);
}

// The bed area a_i (m2; m per metre in plane flow) of a particle of volume V at distance
// d from the wall, support = 2h.
inline double bedAreaShare(double volume, double distance, double support) {
    const double h = 0.5 * support, R = std::max(distance, 0.0) / h;
    const double w = R < 1.0 ? 1.0 - 1.5 * R * R + 0.75 * R * R * R : R < 2.0 ? 0.25 * (2.0 - R) * (2.0 - R) * (2.0 - R) : 0.0;
    return volume * 2.0 * (2.0 / (3.0 * h)) * w;
}

// What the law needs of one particle's contact with the wall.
struct Contact {
    Vec3 vRel;          // particle velocity relative to the wall, m/s
    Vec3 n;             // the wall's unit normal towards the particle
    double normalPush;  // the wall's force on the particle along n, N (<= 0: none)
    double m, rho;      // the particle's mass (kg) and density (kg/m3)
    double distance;    // from the wall, m
    double support;     // 2h, m
};

// The shear force S a_i on the particle (N), against its slip, capped at m |u| / dt.
// g: the magnitude of gravity (m/s2), t: the time since release (s).
inline Vec3 force(const BasalLaw& b, const Contact& c, double g, double t, double dt) {
    if (!b.resists() || c.normalPush <= 0.0) return Vec3::Zero();
    const Vec3 vt = c.vRel - c.vRel.dot(c.n) * c.n;
    const double u = vt.norm();
    if (u == 0.0) return Vec3::Zero();
    double S = 0.0;  // times a_i: N
    switch (b.law) {
        case BasalLawKind::Coulomb:
            if (b.mu <= 0.0) return Vec3::Zero();
            S = coulombCoefficient(b, u) * c.normalPush;
            break;
        case BasalLawKind::Voellmy: {
            const double area = bedAreaShare(c.m / c.rho, c.distance, c.support);
            S = b.mu * c.normalPush + c.rho * g * u * u / b.xi * area;
            if (b.cohesion > 0.0 && area > 0.0)
                S += (1.0 - b.mu) * b.cohesion * area * (1.0 - std::exp(-c.normalPush / (area * b.cohesion)));
            break;
        }
        case BasalLawKind::PorePressureCoulomb: {
            const double lambda = std::isfinite(b.pore_pressure_relaxation)
                                      ? b.pore_pressure_ratio * std::exp(-t / b.pore_pressure_relaxation)
                                      : b.pore_pressure_ratio;
            S = b.mu * (1.0 - lambda) * c.normalPush;
            break;
        }
        default: return Vec3::Zero();
    }
    return -std::min(S, c.m * u / dt) * (vt / u);
}

}  // namespace sabo::solver::basal
