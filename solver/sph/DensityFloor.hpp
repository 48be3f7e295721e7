#pragma once
// Floor on the density of the pair terms (our addition to docs/physics.md 2; SolverConfig::
// density_floor, case key simulate.density_floor). In the volumes m_j/rho_j of the velocity
// gradient, in sigma/rho^2 of the momentum equation, in the artificial viscosity and in the
// EOS (pressure, sound speed), every particle counts with
//   rho_pair = max(rho, rho_cut),  rho_cut = rho0 (1 + p_cut / k0)^(1/gamma),
// the density at which the Murnaghan EOS reaches the cut-off p_cut (rho0 for the slurry's
// p_cut = 0). rho itself, the continuity variable, is left as it is: the pressure is the
// same (p(rho) = p_cut for every rho < rho_cut), the sound speed is the liquid's
// (c0 (rho/rho0)^3 falls towards 0 with rho, which would switch the artificial viscosity
// off for exactly the sparse, fast particles at a thin front, and goes negative with rho).
// Why: the continuity equation integrates exactly to
//   rho_i(t) - sum_j m_j W_ij(t) = rho_i(0) - sum_j m_j W_ij(0)
// (d/dt W_ij = v_ij . grad_i W_ij), so a particle that separates from the bulk keeps
// rho_i(0) - sum_{j != i} m_j W_ij(0): about 0.3 rho0 for one from the interior
// (h = 1.05 L0, cubic spline), and a few percent of rho0 in a splash. That number is
// right as geometry (its pressure stays p_cut until it has its neighbours back, and it
// returns to rho0 when it does), but not as the slurry's own density: a liquid at or above
// its cut-off pressure does not expand (the slurry carries no tension: the gap between
// separating particles is air, not thinner slurry). Used as a density, it makes the
// particle push with (rho0/rho)^2 times its stress and count rho0/rho times its volume in
// its neighbours' velocity gradient when it meets the bulk again, which can make a run
// diverge. Clamping rho itself instead (rho <- max(rho, rho_cut)) is worse: it forgets the
// gap, so the particle is compressed as soon as it touches anything again, and every
// stretch-and-recompress cycle adds energy (a terrain run speeds up, the dam-break fronts
// of V2 move away from the experiments). Because p = p_cut wherever rho < rho_cut, p/rho^2 changes only
// by the floor in the denominator, and momentum stays exactly conserved (the pair terms
// stay antisymmetric: both particles of a pair use the same two pair densities).
#include <algorithm>
#include <cmath>

#include "solver/core/Material.hpp"

namespace sabo::solver::density_floor {

// rho_cut of material m, kg/m^3; 0 when the cut-off lies below the EOS's -k0 (no floor).
inline double of(const MaterialParams& m) {
    const double base = 1.0 + m.p_cut / m.bulkModulus();
    return base > 0.0 ? m.rho0 * std::pow(base, 1.0 / m.gamma) : 0.0;
}

inline double apply(double rho, double floor) { return std::max(rho, floor); }

}  // namespace sabo::solver::density_floor
