#pragma once
// Rigid parts of a generic simulate case as solver triangle surfaces, normals pointing to
// the side where the fluid is (solver/walls/TriangleSurface.hpp): closed boxes and
// cylinders (fluid outside) and one physical group of a .msh file written by
// build-terrain (its terrain faces up, its closed structures face outwards, which is
// the fluid side in both cases). Open tanks are solver::openBox.
#include <filesystem>
#include <string>

#include "mesh/SurfaceMesh.hpp"
#include "solver/walls/TriangleSurface.hpp"

namespace sabo {

// Closed box [lo, hi] as one part `name`, normals outwards. dim 2: the four faces
// normal to x and z only, spanning y in [lo.y, hi.y].
solver::TriangleSurface closedBox(const solver::Vec3& lo, const solver::Vec3& hi, int dim, const std::string& name);

// Closed cylinder as one part: base centre, unit axis (x, y or z), radius, height;
// `segments` facets around. dim 2 (axis y): the side only (the caps would be the
// out-of-plane faces), spanning y in [base.y, base.y + height].
solver::TriangleSurface closedCylinder(const solver::Vec3& base, char axis, double radius, double height,
                                       int segments, int dim, const std::string& name);

// The triangles of part index `part` of a surface mesh, as one part `name` (only the
// nodes they use). Throws InputError naming `where` when they are malformed.
solver::TriangleSurface meshPart(const mesh::SurfaceMesh& m, int part, const std::string& name,
                                 const std::string& where);

// The triangles of physical group `group` of a .msh file, as one part `name`.
// Throws InputError naming `where` if the file is missing or lacks the group
// (listing the groups it has).
solver::TriangleSurface meshGroup(const std::filesystem::path& file, const std::string& group, const std::string& name,
                                  const std::string& where);

}  // namespace sabo
