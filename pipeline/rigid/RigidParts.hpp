#pragma once
// The rigid parts of a generic case ([[rigid]]: open_tank, box, cylinder, drum, mesh) as
// solver triangle surfaces, with the rule for where particles must not start. Read by
// build-terrain (which writes them as mesh/rigid.msh) and by simulate (its walls), so the
// two stages build the very same triangles. The geometry needs two keys of [simulate] and
// no other: simulate.dimension (a 2D run's plane walls span the particle plane) and
// simulate.particle_spacing (that span's width and the cylinders' facet length).
#include <functional>
#include <string>
#include <vector>

#include "pipeline/case/CaseFile.hpp"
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
};

// [[rigid]] for a run of dimension `dim` (2 or 3) and particle spacing `L0` (m). Throws
// InputError naming the key for a missing or bad value, a missing mesh file or group.
std::vector<RigidPart> readRigidParts(const CaseFile& cf, int dim, double L0);

// The same with dim and L0 read from simulate.dimension and simulate.particle_spacing
// (required), the only [simulate] keys read (build-terrain on a generic case).
std::vector<RigidPart> readRigidParts(const CaseFile& cf);

// Case values as the solver's vectors, for the readers of both stages: a three-number key
// [x, y, z], and a vector as the case file writes it (for messages).
namespace case_values {
solver::Vec3 vec(const CaseFile& cf, const std::string& key);
std::string text(const solver::Vec3& v);
}  // namespace case_values

}  // namespace sabo
