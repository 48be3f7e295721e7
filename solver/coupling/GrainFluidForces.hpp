#pragma once
// SPH-DEM interaction forces (PHYSICS.md section 4), each term switchable:
//   drag      F_d = beta V_k (u_k - v_k) / (1 - eps_k)              (DragLaw.hpp)
//   buoyancy  F_b = -V_k (grad p)_k   (a grain at rest in still fluid: rho_f V_k g upwards)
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
};

// Drag + buoyancy on each grain, N (written to force, sized to the grains).
void grainFluidForces(const dem::Grains& grains, const FluidAtGrains& fluid, const GrainFluidParams& params,
                      std::vector<Vec3>& force);

// Adds the reaction of `force` (the grains' coupling forces) to the SPH accelerations `accel`
// (m/s^2, one per fluid particle). grainGrid: on grains.x with cell >= kernel.support().
void addReactionToFluid(const Particles& fluid, const dem::Grains& grains, const CellGrid& grainGrid,
                        const Kernel& kernel, const FluidAtGrains& sampled, const std::vector<Vec3>& force,
                        std::vector<Vec3>& accel);

}  // namespace sabo::solver::coupling
