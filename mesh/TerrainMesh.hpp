#pragma once
// Heightfield -> rigid shell of triangles over the DEM's valid area.
//
// Steps: (1) outline of the valid cells (ValidOutline, corner-cut at cell-edge
// midpoints), (2) gmsh plane surfaces from the outline, in coordinates local to
// the grid's south-west corner (projected coordinates are ~1e6 m, which would
// cost the 2D mesher precision), (3) 2D Delaunay mesh with a size field graded
// away from the flow path, (4) z of every node from Heightfield::ground (equals
// Heightfield::sample wherever that is defined; normalised bilinear in the outer
// half-cell band), (5) triangles turned counter-clockwise seen from above.
#include "mesh/SurfaceMesh.hpp"
#include "terrain/Geometry.hpp"
#include "terrain/Heightfield.hpp"

#include <vector>

namespace sabo::mesh {

struct TerrainMeshOptions {
    double edgeLength = 2.0;     // target edge length near the flow path (m), > 0
    double farEdgeLength = 0.0;  // edge length away from the flow path (m); 0 = uniform edgeLength
    std::vector<Vec2> flowPath;  // polyline (e.g. the thalweg); empty = uniform
    // Distance from the flow path within which edgeLength applies (m); the size
    // then grows linearly to farEdgeLength over another flowPathWidth.
    double flowPathWidth = 60.0;
};

// Target edge length at distance d from the flow path (the size field used).
double terrainEdgeLength(const TerrainMeshOptions& options, double distance);

// One part named "terrain". Throws sabo::InputError for bad options or a DEM
// without valid cells.
SurfaceMesh meshTerrain(const Heightfield& dem, const TerrainMeshOptions& options);

}  // namespace sabo::mesh
