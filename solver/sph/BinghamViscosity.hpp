#pragma once
// Null material deviatoric stress with Bingham-Papanastasiou viscosity
// (Papanastasiou 1987, J. Rheol. 31:385; docs/physics.md section 2.2):
//   s = 2 mu_eff D',  mu_eff = mu + tau_y (1 - exp(-m gdot)) / gdot,  gdot = sqrt(2 D':D'),
//   capped at mu_max; tau_y = 0 gives a Newtonian fluid.
#include <algorithm>
#include <cmath>

#include "solver/core/Material.hpp"
#include "solver/core/Vec3.hpp"

namespace sabo::solver::bingham {

inline double effectiveViscosity(double gdot, const MaterialParams& m) {
    if (m.tau_y <= 0.0) return m.mu;
    const double mg = m.papanastasiou_m * gdot;
    // Limit gdot -> 0 of (1 - exp(-m gdot))/gdot is m; expm1 keeps it accurate near 0.
    const double plug = mg > 1e-12 ? -std::expm1(-mg) / gdot : m.papanastasiou_m;
    return std::min(m.mu + m.tau_y * plug, m.mu_max);
}

// Deviatoric stress for strain rate D (any trace: the deviator is taken here).
inline Sym3 stress(const Sym3& D, const MaterialParams& m, double* muEff = nullptr) {
    const Sym3 Dd = D.deviator();
    const double mu = effectiveViscosity(std::sqrt(2.0 * Dd.ddot()), m);
    if (muEff) *muEff = mu;
    return Dd * (2.0 * mu);
}

}  // namespace sabo::solver::bingham
