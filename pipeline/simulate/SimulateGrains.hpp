#pragma once
// The DEM half of a simulate case (docs/physics.md sections 3-5): [[grain_material]] tables,
// [[grains]] blocks and the [coupling] table, read and checked before any work. Errors
// are sabo::InputError naming the file, key and value.
#include <string>
#include <vector>

#include <optional>

#include "pipeline/case/ParamGroup.hpp"
#include "solver/CoupledSolver.hpp"
#include "solver/dem/GrainPacking.hpp"

namespace sabo {

// A [[grain_material]] as the case declares it: the material, the contact controls that
// are run-wide (LS-DYNA *CONTROL_DISCRETE_ELEMENT: every grain material gives the same),
// and the alternative ways of giving the stiffnesses.
struct GrainMaterialSpec {
    solver::dem::GrainMaterial material;
    solver::dem::DemParams contact;
    std::optional<double> bulkModulus;  // Pa, instead of youngs_modulus
    std::optional<double> stiffness;    // N/m, direct K_n instead of normk
};

struct GrainBlock {
    std::string key;           // "grains[0]", for messages
    std::string materialName;  // as the case names it
    std::optional<double> radius;  // m: one radius for all (else the block's size distribution)
    solver::dem::PackedBlock block;
};

struct GrainContext {
    const std::vector<solver::dem::GrainMaterial>& materials;
    int dim = 3;
};

const ParamGroup<GrainMaterialSpec>& grainMaterialParameters();  // [[grain_material]]
const ParamGroup<GrainBlock, GrainContext>& grainParameters();  // [[grains]]
const ParamGroup<solver::CouplingParams>& couplingParameters();  // [coupling]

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
    std::string fingerprint;  // "key=value" lines of the grain keys (checkpoint guard)
};

// config: the SPH run's (grains need 3D; its gravity and the wall penalty scales of
// [simulate.contact] are the grains' too).
GrainCase readGrainCase(const CaseFile& cf, const solver::SolverConfig& config);

}  // namespace sabo
