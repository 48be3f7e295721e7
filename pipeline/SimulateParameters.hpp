#pragma once
// The case-file parameters of `pipeline simulate`, declared once in SimulateParameters.cpp
// (the grains' in SimulateGrains.cpp, a terrain case's [seeding] and [[scenario]] in
// TerrainSimulateParameters.cpp): the numerics ([simulate] into solver::SolverConfig),
// the run control and the outflow boundary ([simulate] into SimulationCase), the
// materials, fluid blocks and rigid parts. readSimulationCase (SimulateSetup.cpp) reads
// them through these groups.
#include "pipeline/ParamGroup.hpp"
#include "pipeline/SimulateSetup.hpp"

#include <filesystem>
#include <string>
#include <vector>

namespace sabo {

// A [[rigid]] part as the case declares it (readRigids makes its surface).
struct RigidSpec {
    std::string name, type;
    solver::Vec3 min = solver::Vec3::Zero(), max = solver::Vec3::Zero();  // open_tank, box
    solver::Vec3 center = solver::Vec3::Zero();                           // cylinder, drum
    double radius = 0, height = 0;
    solver::Vec3 angularVelocity = solver::Vec3::Zero();
    std::string axis = "z";
    std::filesystem::path file;  // mesh
    std::string group;
};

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
