#pragma once
// The plan footprint of a triangle surface: the union of its triangles seen from above
// (projected onto the x-y plane), binned for a fast point query. Whether a point lies
// over a terrain is whether its (x, y) falls inside one of the terrain mesh's triangles:
// build-terrain meshes the outline of the DEM's valid cells (mesh/TerrainMesh.hpp,
// corner-cut, any shape and with holes: a DEM interpolated from scattered points has no
// data outside their hull), so the footprint is not the DEM's bounding box.
// Triangles seen edge-on from above (walls, the faces of a structure's sides) cover no
// area and are left out.
#include <cstdint>
#include <vector>

#include "solver/walls/TriangleSurface.hpp"

namespace sabo::solver {

class PlanFootprint {
public:
    PlanFootprint() = default;
    // The triangles of `surface` whose part is `part` (-1: every part).
    PlanFootprint(const TriangleSurface& surface, int part = -1);

    bool empty() const { return tri_.empty(); }
    std::size_t triangleCount() const { return tri_.size(); }
    // (x, y) inside or on the edge of a triangle (closed: a point on an edge shared by two
    // triangles is inside both; relative tolerance 1e-9 of the triangle's size).
    bool contains(double x, double y) const;
    double lowestZ() const { return zMin_; }  // m, lowest node of the triangles kept

private:
    struct Tri {  // a, b, c in the plane; 1 / (twice the signed area)
        double ax, ay, bx, by, cx, cy, inv2A;
    };
    std::vector<Tri> tri_;
    double x0_ = 0, y0_ = 0, cell_ = 1, zMin_ = 0;
    int nx_ = 0, ny_ = 0;
    std::vector<std::uint32_t> binStart_, binTri_;
    // Per bin: wholly inside (1) or wholly outside (2) the footprint, or crossed by its outline
    // (0: the triangles are tested). Most queries (a flow far from the model's edge, material
    // long gone) end at the bin, without testing its triangles.
    std::vector<std::uint8_t> binKind_;
    bool containsByTriangles(std::size_t bin, double x, double y) const;
    void classifyBins(const TriangleSurface& s, const std::vector<std::uint32_t>& kept);
};

}  // namespace sabo::solver
