#pragma once
// SPH-DEM interaction forces (docs/physics.md section 4), each term switchable:
//   drag      F_d = beta V_k (u_k - v_k) / (1 - eps_k)              (DragLaw.hpp)
//   buoyancy  F_b = -V_k (grad p)_k   (a grain at rest in still fluid: rho_f V_k g upwards)
//   stress    F_s = V_k (div s)_k     (the locally averaged coupling, docs/physics.md 4b)
//   reaction  a_a += -sum_k (F_d + F_b)_k (m_a/rho_a) W_ak / (m_a S_k)   on every SPH particle
// The reaction spreads each grain's force over the fluid with the same Shepard weights that
// sampled the fluid, so the fluid receives exactly minus what the grains get (Newton's third
// law; round-off only). A grain with no fluid around it (S_k = 0) feels nothing.
#include <vector>

#include "solver/coupling/DragLaw.hpp"
#include "solver/coupling/FluidAtGrains.hpp"

namespace sabo::solver::coupling {

struct GrainFluidParams {
    double sphericity = 1.0;  // phi, (0, 1] (paper: 1, 0.667, 0.333, 0.167)
    bool drag = true;
    bool buoyancy = true;
    bool reaction = true;     // off: one-way coupling (the fluid does not feel the grains)
    bool stress = false;      // F_s (the locally averaged coupling sets it)
    DragCorrelation correlation = DragCorrelation::ErgunWenYu;
};

// Drag + buoyancy (+ stress) on each grain, N (written to force, sized to the grains).
void grainFluidForces(const dem::Grains& grains, const FluidAtGrains& fluid, const GrainFluidParams& params,
                      std::vector<Vec3>& force);

// Adds the reaction of `force` (the grains' coupling forces) to the SPH accelerations `accel`
// (m/s^2, one per fluid particle), over the pairs the sampling used. Each fluid particle sums
// its grains in grainGrid's cell order (grainGrid: built on grains.x), the same for any thread
// count; `sum` is scratch (resized to the fluid). The scatter runs on one thread: one pass
// over the pairs with their kernel values, cheaper than the many grain candidates per fluid
// particle a grid walk from the fluid side tests.
// fluidRho: the densities the sampling used (sampleFluidAtGrains; null: fluid.rho).
void addReactionToFluid(const Particles& fluid, const KernelPairs& pairs, const CellGrid& grainGrid,
                        const FluidAtGrains& sampled, const std::vector<Vec3>& force, std::vector<Vec3>& sum,
                        std::vector<Vec3>& accel, const std::vector<double>* fluidRho = nullptr);

}  // namespace sabo::solver::coupling
