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
            const DragInput in{fluid.porosity[k], d, params.sphericity, fluid.rho[k], fluid.mu[k]};
            f += dragForce(in, volume, fluid.velocity[k], grains.v[k]);
        }
        if (params.buoyancy) f -= volume * fluid.gradP[k];
        force[k] = f;
    });
}

void addReactionToFluid(const Particles& fluid, const dem::Grains& grains, const CellGrid& grainGrid,
                        const Kernel& kernel, const FluidAtGrains& sampled, const std::vector<Vec3>& force,
                        std::vector<Vec3>& accel) {
    // Per grain, the force per unit Shepard weight; each fluid particle gathers its grains.
    const double support = kernel.support();
    dem::forEachGrain(fluid.size(), [&](std::size_t a) {
        Vec3 acc = Vec3::Zero();
        grainGrid.forEachNear(grains.x, fluid.x[a], support, [&](std::uint32_t k, const Vec3&, double r2) {
            if (!(sampled.shepard[k] > 0.0)) return;
            acc -= force[k] * (kernel.W(std::sqrt(r2)) / sampled.shepard[k]);
        });
        accel[a] += acc / fluid.rho[a];  // (m_a/rho_a) W / (m_a S_k) = W / (rho_a S_k)
    });
}

}  // namespace sabo::solver::coupling
