#pragma once
// Check dams and buildings as rigid solids: plan footprints extruded
// vertically between ground-derived levels (OpenCASCADE solids through gmsh),
// meshed on their boundary into closed, outward-facing triangle parts.
#include "mesh/SurfaceMesh.hpp"
#include "terrain/Geometry.hpp"
#include "terrain/Heightfield.hpp"

#include <string>
#include <vector>

namespace sabo::mesh {

struct StructureSpec {
    std::string name;
    enum class Kind { Wall, Block } kind = Kind::Block;
    std::vector<Vec2> crestLine;  // Wall: crest line (polyline), thickness across it
    Ring footprint;               // Block: footprint polygon (a repeated closing vertex is fine)
    double thickness = 0;         // Wall thickness (m)
    double height = 0;            // m
};

struct StructureSolid {
    std::string name;
    double baseZ = 0, topZ = 0;  // m
    double footprintArea = 0;    // m2, of the OCC footprint face
    double volume = 0;           // m3, of the OCC solid
};

// Levels, with ground = Heightfield::ground:
//  Wall:  footprint = wallFootprint(crestLine, thickness) (flat ends, mitred
//         joints); base = lowest ground on the crest line (sampled every
//         cell/8 and at its vertices); crest = base + height.
//  Block: base = lowest ground under the footprint, top = highest ground under
//         the footprint + height (ground sampled at the cell centres inside the
//         footprint, its vertices and every cell/8 along its edges: the
//         extremes of a bilinear surface lie at centres or on the boundary).
// Each solid is meshed with triangles of about edgeLength and appended to `out`
// as a closed part named after the structure, normals outwards.
// Throws sabo::InputError naming the structure when its name is empty or used
// twice, its height, thickness or geometry is invalid, or any part of its
// footprint lies outside the DEM's valid cells.
std::vector<StructureSolid> meshStructures(const std::vector<StructureSpec>& specs, const Heightfield& dem,
                                           double edgeLength, SurfaceMesh& out);

}  // namespace sabo::mesh
