#pragma once
// The DEM half of a simulate case (PHYSICS.md sections 3-5): [[grain_material]] tables,
// [[grains]] blocks and the [coupling] table, read and checked before any work. Errors
// are sabo::InputError naming the file, key and value.
#include <string>
#include <vector>

#include "pipeline/case/CaseFile.hpp"
#include "solver/CoupledSolver.hpp"
#include "solver/dem/GrainPacking.hpp"

namespace sabo {

std::vector<ParamSpec> grainParameters();

struct GrainBlock {
    std::string key;  // "grains[0]", for messages
    solver::dem::PackedBlock block;
};

// Grains placed one by one (a terrain case's sediment zones, pipeline/TerrainSimulate).
struct SeededGrains {
    std::string key;  // "sediment zone 'transfer'", for messages
    int material = 0;
    std::vector<solver::Vec3> centres;  // local coordinates, m
    std::vector<double> radii;          // m
};

struct GrainCase {
    std::vector<solver::dem::GrainMaterial> materials;
    solver::dem::DemParams dem;  // run-wide contact controls (the same in every grain material)
    std::vector<GrainBlock> blocks;
    std::vector<SeededGrains> seeded;
    solver::CouplingParams coupling;
    bool empty() const { return blocks.empty() && seeded.empty(); }
    std::vector<std::string> materialNames() const;
    std::string fingerprint() const;  // physics parameters as text (checkpoint guard)
};

// dim: the run's dimension (grains need 3D); gravity: the SPH run's, also the grains'.
GrainCase readGrainCase(const CaseFile& cf, int dim, const solver::Vec3& gravity);

}  // namespace sabo
