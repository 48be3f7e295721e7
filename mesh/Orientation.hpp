#pragma once
// Making the triangles of a closed part face outwards. gmsh meshes each CAD face
// in its own parametric orientation, so the triangles of a solid's boundary come
// out with mixed orientations.
#include "mesh/SurfaceMesh.hpp"

namespace sabo::mesh {

// Flips triangles of `part` so that neighbours agree (each shared edge is used
// in opposite directions), one connected component at a time, then turns each
// component so that its enclosed volume is positive. Returns false, leaving the
// orientations partly changed, if the part is not a closed 2-manifold (an edge
// not shared by exactly two triangles) or not orientable.
bool orientOutward(SurfaceMesh& mesh, int part);

}  // namespace sabo::mesh
