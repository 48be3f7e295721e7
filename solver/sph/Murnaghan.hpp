#pragma once
// Murnaghan equation of state (LS-DYNA EOS_MURNAGHAN; Monaghan 1994, "Tait" form):
//   p = k0 [(rho/rho0)^gamma - 1],  k0 = rho0 c0^2 / gamma,  clipped below at p_cut;
//   local sound speed c = c0 (rho/rho0)^((gamma-1)/2)   (docs/physics.md section 2).
#include <algorithm>
#include <cmath>

#include "solver/core/Material.hpp"

namespace sabo::solver::murnaghan {

inline double pressure(double rho, const MaterialParams& m) {
    const double p = m.bulkModulus() * (std::pow(rho / m.rho0, m.gamma) - 1.0);
    return std::max(p, m.p_cut);
}

inline double soundSpeed(double rho, const MaterialParams& m) {
    return m.c0 * std::pow(rho / m.rho0, 0.5 * (m.gamma - 1.0));
}

// Inverse of pressure() above the cut-off: the density at which the EOS gives p.
inline double density(double p, const MaterialParams& m) {
    return m.rho0 * std::pow(1.0 + p / m.bulkModulus(), 1.0 / m.gamma);
}

}  // namespace sabo::solver::murnaghan
