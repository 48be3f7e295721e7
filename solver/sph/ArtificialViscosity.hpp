#pragma once
// Monaghan artificial viscosity (Monaghan 1992, Annu. Rev. Astron. Astrophys. 30:543;
// docs/physics.md section 2). For approaching pairs (v_ij . x_ij < 0):
//   Pi_ij = (-alpha c_ij mu_ij + beta mu_ij^2) / rho_ij,
//   mu_ij = h v_ij . x_ij / (r_ij^2 + 0.01 h^2),  c_ij, rho_ij arithmetic pair means.
// Enters the momentum equation as -m_j Pi_ij grad_i W_ij.
#include "solver/core/Vec3.hpp"

namespace sabo::solver::artificial_viscosity {

// vx = v_ij . x_ij.
inline double pi(double vx, double r2, double h, double ci, double cj, double rhoi, double rhoj, double alpha,
                 double beta) {
    if (vx >= 0.0) return 0.0;
    const double mu = h * vx / (r2 + 0.01 * h * h);
    return (-alpha * 0.5 * (ci + cj) * mu + beta * mu * mu) / (0.5 * (rhoi + rhoj));
}

}  // namespace sabo::solver::artificial_viscosity
