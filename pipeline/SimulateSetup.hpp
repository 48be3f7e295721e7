#pragma once
// The simulate case read from the case file and checked before any work: every rule the
// schema cannot express (a fluid block's material exists, L0 fits the fluid blocks, c0
// is at least 10 x the case's velocity scale, meshes and their groups exist, fluid and
// walls do not overlap). Errors are sabo::InputError naming the file, the key and the
// value, e.g. "case.toml: material[0].c0 = 5: below 10 x velocity scale ...".
#include <functional>
#include <string>
#include <vector>

#include "pipeline/CaseFile.hpp"
#include "solver/Solver.hpp"

namespace sabo {

struct FluidBlock {
    std::string key;  // "fluid[0]", for messages
    int material = 0;
    solver::Vec3 lo, hi, velocity;
    bool hydrostatic = true;
};

struct RigidPart {
    std::string key;  // "rigid[0]"
    std::string name, type;
    solver::TriangleSurface surface;
    // Where particles must not start, beyond the L0/2 clearance near the surface (deep
    // inside a closed box or cylinder, outside an open tank); empty for meshes.
    std::function<bool(const solver::Vec3&)> forbidden;
};

struct SimulationCase {
    std::string file;  // case file, for messages
    solver::SolverConfig config;
    std::vector<solver::MaterialParams> materials;
    std::vector<FluidBlock> fluids;
    std::vector<RigidPart> rigids;
    double endTime = 0, outputInterval = 0, probeInterval = 0, checkpointInterval = 0;
    double velocityScale = 0, fallHeight = 0;  // m/s, m
    int threads = 0;
    // Physics parameters as text: a checkpoint of a different case must not be resumed.
    std::string fingerprint() const;
};

// Reads and checks everything that needs no particles.
SimulationCase readSimulationCase(const CaseFile& cf);

// A solver with the case's walls; with fillParticles also the fluid blocks, after which
// the fluid-wall overlap is checked (throws InputError naming both blocks).
solver::Solver buildSolver(const SimulationCase& sc, bool fillParticles);

}  // namespace sabo
