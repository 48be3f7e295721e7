#pragma once
// `pipeline build-terrain` on a generic case (no [terrain], rigid parts in [[rigid]]):
// the stage writes the case's rigid parts as DIR/mesh/rigid.msh, one named physical group
// per part, so every case goes through the same stages and its walls open in gmsh or
// ParaView before a run. The meshes are the very triangles simulate builds
// (rigid/RigidParts.hpp); of the simulation part of the case only the two keys the
// geometry needs are read, simulate.dimension and simulate.particle_spacing.
#include "pipeline/case/CaseFile.hpp"

#include <filesystem>

namespace sabo {

// Throws InputError (as simulate would) for a case whose rigid parts are invalid or which
// has none.
void buildRigidMeshes(const CaseFile& config, const std::filesystem::path& outDir);

}  // namespace sabo
