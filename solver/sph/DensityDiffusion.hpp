#pragma once
// delta-SPH density diffusion (Molteni & Colagrossi 2009, Comput. Phys. Commun. 180:861),
// our addition to damp pressure noise; delta = 0 reproduces the plain scheme. Pair term:
//   d rho_i/dt += delta h c0 psi_ij . grad_i W_ij m_j/rho_j,
//   psi_ij = 2 (rho_j - rho_i) (x_j - x_i) / (r_ij^2 + 0.01 h^2).
// Note: without the hydrostatic correction of Fourtakas et al. (2019) it slightly
// perturbs a column at rest near the free surface; keep delta small (~0.1).
#include "solver/core/Vec3.hpp"

namespace sabo::solver::density_diffusion {

// xg = x_ij . grad_i W_ij.
inline double pair(double delta, double h, double c0, double rhoi, double rhoj, double mj, double xg, double r2) {
    return delta * h * c0 * 2.0 * (rhoj - rhoi) * (-xg) / (r2 + 0.01 * h * h) * mj / rhoj;
}

}  // namespace sabo::solver::density_diffusion
