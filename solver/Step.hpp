#pragma once
// One step of a run, stage by stage: kick-drift-kick leapfrog of the fluid (docs/physics.md 7)
// and, in a coupled run, the grains' stages between the fluid's wall contact and its
// closing half kick (docs/physics.md 3-5; CoupledSolver.hpp says why there). Solver::step runs
// it for the fluid alone (Grains = void: the grains' stages are absent), CoupledSolver::step
// with the grains. Each stage is one function of Solver or CoupledSolver.
#include <stdexcept>
#include <type_traits>

#include "solver/Solver.hpp"

namespace sabo::solver {

template <class Grains>
StepInfo leapfrogStep(Solver& fluid, Grains* grains) {
    if (!fluid.ready_) throw std::logic_error("Solver::step before initialize() or resume()");
    const StepLimit limit = fluid.chooseTimeStep();
    const double dt = limit.dt;
    fluid.openingKickAndDrift(dt);
    fluid.removeOutflow();
    fluid.updateNeighbours();
    fluid.findWallHits();
    fluid.stressAndDensityRate(dt);
    fluid.advanceDensityAndPressure(dt);
    fluid.pairForcesAndGravity();
    fluid.wallContact(dt);
    if constexpr (!std::is_void_v<Grains>) {
        grains->advanceGrains(dt);   // DEM sub-steps, under the last step's coupling forces
        grains->removeGrainOutflow();
        grains->grainFluidForces();  // drag and buoyancy on the grains, the reaction in the fluid's a
    }
    fluid.closingKick(dt);
    return fluid.finishStep(limit);
}

}  // namespace sabo::solver
