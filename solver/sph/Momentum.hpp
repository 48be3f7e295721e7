#pragma once
// SPH momentum equation with the full stress sigma = -p I + s (Libersky & Petschek 1991;
// docs/physics.md section 2), pair contribution:
//   dv_i/dt += m_j (sigma_i/rho_i^2 + sigma_j/rho_j^2 - Pi_ij I) . grad_i W_ij
// Symmetric in i, j, so pair forces cancel: momentum is conserved to round-off.
#include "solver/core/Vec3.hpp"

namespace sabo::solver::momentum {

// sOverRho2 = s/rho^2 of each particle, pOverRho2 = p/rho^2; piij the artificial viscosity.
inline Xyz pair(double mj, double pOverRho2i, double pOverRho2j, const Sym3& sOverRho2i, const Sym3& sOverRho2j,
                double piij, const Xyz& gradW) {
    const Xyz sg = (sOverRho2i + sOverRho2j) * gradW;
    const double q = pOverRho2i + pOverRho2j + piij;
    return {mj * (sg.x - q * gradW.x), mj * (sg.y - q * gradW.y), mj * (sg.z - q * gradW.z)};
}

}  // namespace sabo::solver::momentum
