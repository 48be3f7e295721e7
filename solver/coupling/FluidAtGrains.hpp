#pragma once
// The fluid as each DEM grain sees it (docs/physics.md section 4), from the SPH particles a and
// the other grains l within 2 h_c of grain k:
//   Shepard sum        S_k = sum_a (m_a/rho_a) W_ka
//   fluid velocity     u_k = sum_a (m_a/rho_a) v_a W_ka / S_k   (density, viscosity alike)
//   porosity           eps_k = 1 - sum_l V_l W(x_k - x_l, h_c), clipped to [eps_min, 1]
//   pressure gradient  docs/physics.md form: sum_a (m_a/rho_a)(p_a - p~_k) grad_k W_ka, p~_k the
//                      Shepard pressure; or (default, our addition) the kernel-weighted
//                      least-squares linear fit of p around x_k (moving least squares, first
//                      order), exact for any linear pressure field even where the kernel is cut
//                      by a wall or the free surface -- a grain resting on the bottom of a
//                      tank sees half a kernel, and the plain form then misses its buoyancy;
//                      or the gated fit (GatedFit below): the fit where the neighbours span
//                      the kernel, the plain form where they do not.
//   stress divergence  (locally averaged coupling only, docs/physics.md 4b) the same Shepard
//                      difference form on the deviatoric stress:
//                      sum_a (m_a/rho_a)(s_a - s~_k) . grad_k W_ka
// With the locally averaged coupling rho_a is the apparent density eps_a rho_f: the volumes
// m_a/rho_a are the mixture's, and the density at the grain is the intrinsic rho_a / eps_a.
// Gather-style over grains (each grain writes its own entries), deterministic. The SPH
// neighbours (and the grains of the porosity sum) come from KernelPairs lists, found once per
// step with their kernel values.
#include <optional>
#include <string_view>
#include <vector>

#include "solver/coupling/KernelPairs.hpp"

#include "solver/core/Kernel.hpp"
#include "solver/core/Particles.hpp"
#include "solver/dem/Grains.hpp"
#include "solver/neighbors/CellGrid.hpp"

namespace sabo::solver::coupling {

enum class PressureGradient { ShepardDifference, LinearFit, GatedFit };

// The scheme of a case-file name (coupling.pressure_gradient: "shepard_difference",
// "linear_fit", "gated_fit"); nullopt for any other.
std::optional<PressureGradient> pressureGradientNamed(std::string_view name);

// GatedFit: the linear fit's gradient (C^-1 r, C the kernel-weighted covariance of the
// neighbours' positions about their mean, r that of p with position) where the neighbours
// span the kernel -- C's least eigenvalue at least kFitSpan times its largest and the
// Shepard sum at least kFitShepard -- and the Shepard difference elsewhere (a thin sheet, a
// front of a few particles), where the plain fit's gradient is ill-conditioned and throws
// the grains. The same fit as LinearFit's 4 x 4 solve (its Schur complement), computed from
// the 3 x 3 moments: faster than the gate on the 4 x 4 moments plus their LU solve.
inline constexpr double kFitSpan = 0.25;
inline constexpr double kFitShepard = 0.5;

struct FluidAtGrains {
    std::vector<double> shepard;   // S_k (0: no fluid nearby)
    std::vector<double> porosity;  // eps_k
    std::vector<double> rho, mu;   // fluid density kg/m^3 and viscosity Pa s at the grain
    std::vector<double> pressure;  // Pa
    std::vector<Vec3> velocity;    // u_k, m/s
    std::vector<Vec3> gradP;       // Pa/m
    std::vector<Vec3> divStress;   // Pa/m (zero unless SamplingParams::stress_divergence)
    std::vector<double> fluidVolume;  // scratch: m_a / rho_a of each SPH particle, once per call
};

struct SamplingParams {
    double porosity_min = 0.2;  // lower clip of eps, (0, 1)
    PressureGradient pressure_gradient = PressureGradient::LinearFit;
    bool stress_divergence = false;  // also sample div s (the locally averaged coupling)
    // The porosity at a grain as the Shepard mean of the fluid's fraction eps_a around it
    // (the locally averaged coupling: the same field the fluid sees, with its wall images;
    // FluidFraction.hpp); a dry grain keeps the grains' sum.
    bool porosity_from_fluid = false;
};

// Porosity a lone grain of diameter d computes for itself: the sum over l includes l = k,
// so eps = 1 - (pi d^3 / 6) W(0) = 1 - d^3 / (6 h_c^3) (3D cubic spline). With h_c near d it
// is far below 1 -- 0.79 for V6 (d 2.7 mm, h 2.5 mm) and negative, clipped to eps_min, for
// V5 (d 4 mm, h 2.1 mm) -- which puts lone grains in the Ergun regime. A case should pick
// h_c >= 1.5 d or so (eps >= 0.95); validation can call this to check.
inline double lonePorosity(const Kernel& kernel, double diameter) {
    return 1.0 - dem::sphereVolume(0.5 * diameter) * kernel.W(0.0);
}

// pairs: the SPH particles around each grain (KernelPairs::build(fluid.x, grid, grains.x, kernel,
// true)); grainPairs: the grains around each grain (build(grains.x, grid, grains.x, kernel, _)).
// muOfMaterial: dynamic viscosity of each SPH material index, Pa s. Only the linear fit
// accumulates its 4 x 4 moment matrix (the Shepard difference needs none).
// fluidRho: the densities rho_a of the volumes m_a/rho_a and of the sampled density, one per
// fluid particle; null: fluid.rho. A run passes the solver's pair densities
// (Solver::pairDensities, DensityFloor.hpp): a lone splash particle's continuity density
// falls through 0, and with it a grain's Shepard sum S_k, which would give the grain a drag
// and the fluid a reaction of 1/S_k.
void sampleFluidAtGrains(const Particles& fluid, const KernelPairs& pairs, const dem::Grains& grains,
                         const KernelPairs& grainPairs, const Kernel& kernel, const std::vector<double>& muOfMaterial,
                         const SamplingParams& params, FluidAtGrains& out, const std::vector<double>* fluidRho = nullptr);

// The same, finding the pairs on sphGrid (built on fluid.x) and grainGrid (on grains.x)
// first: for tests and one-off calls.
void sampleFluidAtGrains(const Particles& fluid, const CellGrid& sphGrid, const dem::Grains& grains,
                         const CellGrid& grainGrid, const Kernel& kernel, const std::vector<double>& muOfMaterial,
                         const SamplingParams& params, FluidAtGrains& out);

}  // namespace sabo::solver::coupling
