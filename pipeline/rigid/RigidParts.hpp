#pragma once
// The rigid parts of a generic case ([[rigid]]: open_tank, box, cylinder, drum, mesh) as
// solver triangle surfaces, with the rule for where particles must not start. Read by
// build-terrain (which writes them as mesh/rigid.msh) and by simulate (its walls), so the
// two stages build the very same triangles. The geometry needs two keys of [simulate] and
// no other: simulate.dimension (a 2D run's plane walls span the particle plane) and
// simulate.particle_spacing (that span's width and the cylinders' facet length).
#include <filesystem>
#include <functional>
#include <limits>
#include <string>
#include <vector>

#include "pipeline/case/ParamGroup.hpp"
#include "solver/core/SolverConfig.hpp"
#include "solver/walls/TriangleSurface.hpp"

namespace sabo {

struct RigidPart {
    std::string key;  // "rigid[0]"
    std::string name, type;
    solver::TriangleSurface surface;
    // Where particles must not start, beyond the L0/2 clearance near the surface (deep
    // inside a closed box or cylinder, outside an open tank); empty for meshes.
    std::function<bool(const solver::Vec3&)> forbidden;
    bool clipsBlocks = false;  // a drum: fluid and grain blocks keep only what lies inside it
    double liftedAt = std::numeric_limits<double>::infinity();  // s: the grains stop seeing it (a gate)
};

// The two [simulate] keys the rigid geometry needs, simulate.dimension (a 2D run's plane
// walls span the particle plane) and simulate.particle_spacing (that span's width and the
// cylinders' facet length), declared here so that build-terrain reads them without the
// simulate stage; simulate reads them into its SolverConfig with the rest of [simulate].
const ParamGroup<solver::SolverConfig>& geometryParameters();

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
    double liftedAt = std::numeric_limits<double>::infinity();  // s
};

// [[rigid]]; its rules need the run's dimension (SolverConfig::dim).
const ParamGroup<RigidSpec, solver::SolverConfig>& rigidParameters();

// [[rigid]] for a run of c.dim (2 or 3) and particle spacing c.particle_spacing (m). Throws
// InputError naming the key for a missing or bad value, a missing mesh file or group.
std::vector<RigidPart> readRigidParts(const CaseFile& cf, const solver::SolverConfig& c);

// The same with the two geometry keys read from the case (build-terrain on a generic case).
std::vector<RigidPart> readRigidParts(const CaseFile& cf);

}  // namespace sabo
