#include "solver/coupling/GrainFluidForces.hpp"

#include <numbers>

#include "solver/dem/GrainLoop.hpp"

namespace sabo::solver::coupling {

void grainFluidForces(const dem::Grains& grains, const FluidAtGrains& fluid, const GrainFluidParams& params,
                      std::vector<Vec3>& force) {
    force.assign(grains.size(), Vec3::Zero());
    dem::forEachGrain(grains.size(), [&](std::size_t k) {
        if (!(fluid.shepard[k] > 0.0)) return;
        const double d = 2.0 * grains.radius[k], volume = dem::sphereVolume(grains.radius[k]);
        Vec3 f = Vec3::Zero();
        if (params.drag) {
            const DragInput in{fluid.porosity[k], d, params.sphericity, fluid.rho[k], fluid.mu[k], params.correlation};
            f += dragForce(in, volume, fluid.velocity[k], grains.v[k]);
        }
        if (params.buoyancy) f -= volume * fluid.gradP[k];
        if (params.stress) f += volume * fluid.divStress[k];
        force[k] = f;
    });
}

void addReactionToFluid(const Particles& fluid, const KernelPairs& pairs, const CellGrid& grainGrid,
                        const FluidAtGrains& sampled, const std::vector<Vec3>& force, std::vector<Vec3>& sum,
                        std::vector<Vec3>& accel, const std::vector<double>* fluidRho) {
    const std::vector<double>& rhoA = fluidRho ? *fluidRho : fluid.rho;
    sum.assign(fluid.size(), Vec3::Zero());
    for (const std::uint32_t k : grainGrid.order()) {
        if (!(sampled.shepard[k] > 0.0)) continue;
        const KernelPairs::Span near = pairs.of(k);
        const Vec3 f = force[k];
        const double shepard = sampled.shepard[k];
        for (std::uint32_t i = 0; i < near.count; ++i) sum[near.j[i]] -= f * (near.W[i] / shepard);
    }
    // (m_a/rho_a) W / (m_a S_k) = W / (rho_a S_k)
    forEachParticle(fluid.size(), [&](std::size_t a) { accel[a] += sum[a] / rhoA[a]; });
}

}  // namespace sabo::solver::coupling
