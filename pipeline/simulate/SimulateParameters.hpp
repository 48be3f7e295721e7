#pragma once
// The case-file parameters of `pipeline simulate`, declared once in SimulateParameters.cpp
// (the grains' in SimulateGrains.cpp, a terrain case's [seeding] and [[scenario]] in
// TerrainSimulateParameters.cpp): the numerics ([simulate] into solver::SolverConfig),
// the run control and the outflow boundary ([simulate] into SimulationCase), the
// materials, fluid blocks and rigid parts. readSimulationCase (SimulateSetup.cpp) reads
// them through these groups.
#include "pipeline/case/ParamGroup.hpp"
#include "pipeline/simulate/SimulateSetup.hpp"

#include <filesystem>
#include <string>
#include <vector>

namespace sabo {


// What the rules of a group need from the groups read before it.
struct FluidContext {
    const std::vector<solver::MaterialParams>& materials;
    const solver::SolverConfig& config;
};
struct RunContext {
    bool terrain = false;  // a terrain case (with [terrain])
};
struct OutflowContext {
    bool terrain = false;
    int dim = 3;
    const std::vector<RigidPart>& rigids;
};

const ParamGroup<solver::SolverConfig>& numericsParameters();      // [simulate]: the solver's numerics
const ParamGroup<SimulationCase, RunContext>& runParameters();     // [simulate]: end time, outputs, rest, threads
const ParamGroup<SimulationCase::OutflowRule, OutflowContext>& outflowParameters();  // [simulate] outflow_*
const ParamGroup<solver::MaterialParams>& materialParameters();    // [[material]]
const ParamGroup<FluidBlock, FluidContext>& fluidParameters();     // [[fluid]]
const ParamGroup<RigidSpec, solver::SolverConfig>& rigidParameters();  // [[rigid]]

}  // namespace sabo
