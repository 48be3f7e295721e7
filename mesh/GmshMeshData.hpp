#pragma once
// Copying a mesh out of the current gmsh model into a SurfaceMesh (call inside
// gmshCall with a session open).
#include "mesh/SurfaceMesh.hpp"

#include <vector>

namespace sabo::mesh {

// The 3-node triangles on the given surfaces (all surfaces if empty) and the
// nodes they use, renumbered densely in increasing gmsh node tag order, with
// triangles in increasing element tag order. No parts are set.
SurfaceMesh extractTriangles(const std::vector<int>& surfaceTags = {});

// The same from given triangles: gmsh element tags, their node tags (3 each) and
// optionally a part per triangle (kept with it through the sort, into
// trianglePart). Node coordinates come from the current model.
SurfaceMesh assembleTriangles(const std::vector<std::size_t>& elemTags, const std::vector<std::size_t>& elemNodes,
                              const std::vector<int>& parts = {});

}  // namespace sabo::mesh
