#include "mesh/Structures.hpp"

#include "mesh/Footprint.hpp"
#include "mesh/Gmsh.hpp"
#include "mesh/GmshMeshData.hpp"
#include "mesh/Orientation.hpp"
#include "core/Error.hpp"

#include <gmsh.h>

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <set>
#include <stdexcept>

namespace sabo::mesh {
namespace {

struct Prism {
    Ring footprint;  // counter-clockwise
    double baseZ = 0, topZ = 0;
};

[[noreturn]] void fail(const StructureSpec& s, const std::string& what) {
    throw InputError(fmt::format("structure '{}': {}", s.name, what));
}

struct GroundRange {
    double lo = INFINITY, hi = -INFINITY;
    void add(double z) { lo = std::min(lo, z); hi = std::max(hi, z); }
};

// Ground levels under a footprint; fails if any of it is off the valid DEM.
GroundRange groundUnder(const StructureSpec& s, const Heightfield& dem, const Ring& footprint) {
    GroundRange r;
    for (const Vec2& p : densifyPolyline(footprint, true, dem.cell() / 8)) {
        const auto z = dem.ground(p.x, p.y);
        if (!dem.inValidCell(p.x, p.y) || !z)
            fail(s, fmt::format("footprint point ({:.2f}, {:.2f}) lies outside the DEM's valid area", p.x, p.y));
        r.add(*z);
    }
    BoundingBox box;
    for (const Vec2& p : footprint) box.add(p);
    const GridSpec& g = dem.grid();
    const int i0 = std::max(0, static_cast<int>(std::floor((box.xmin - g.xmin) / g.cell)));
    const int i1 = std::min(g.nx - 1, static_cast<int>(std::floor((box.xmax - g.xmin) / g.cell)));
    const int j0 = std::max(0, static_cast<int>(std::floor((g.ymax - box.ymax) / g.cell)));
    const int j1 = std::min(g.ny - 1, static_cast<int>(std::floor((g.ymax - box.ymin) / g.cell)));
    for (int j = j0; j <= j1; ++j)
        for (int i = i0; i <= i1; ++i) {
            const Vec2 c{g.centreX(i), g.centreY(j)};
            if (!insideRing(footprint, c)) continue;
            if (!dem.valid(i, j))
                fail(s, fmt::format("the footprint covers a nodata cell at ({:.2f}, {:.2f})", c.x, c.y));
            r.add(dem.at(i, j));
        }
    return r;
}

Prism planWall(const StructureSpec& s, const Heightfield& dem) {
    if (!(s.thickness > 0) || !std::isfinite(s.thickness))
        fail(s, fmt::format("thickness must be > 0 m (got {})", s.thickness));
    Prism p;
    try {
        p.footprint = wallFootprint(s.crestLine, s.thickness);
    } catch (const std::invalid_argument& e) {
        fail(s, e.what());
    }
    groundUnder(s, dem, p.footprint);  // the whole footprint must be on the DEM
    GroundRange crest;
    for (const Vec2& q : densifyPolyline(s.crestLine, false, dem.cell() / 8)) crest.add(*dem.ground(q.x, q.y));
    p.baseZ = crest.lo;
    p.topZ = crest.lo + s.height;
    return p;
}

Prism planBlock(const StructureSpec& s, const Heightfield& dem) {
    Prism p;
    p.footprint = dropRepeatedVertices(s.footprint, 1e-9);
    if (p.footprint.size() < 3)
        fail(s, fmt::format("the footprint needs at least 3 distinct vertices (got {})", p.footprint.size()));
    if (!ringIsSimple(p.footprint)) fail(s, "the footprint polygon crosses itself or has zero area");
    if (signedArea(p.footprint) < 0) std::reverse(p.footprint.begin(), p.footprint.end());
    const GroundRange g = groundUnder(s, dem, p.footprint);
    p.baseZ = g.lo;
    p.topZ = g.hi + s.height;
    return p;
}

// The extruded footprint as an OCC solid, meshed on its boundary; coordinates
// relative to the first footprint vertex while in gmsh.
SurfaceMesh meshPrism(const StructureSpec& s, const Prism& prism, double edgeLength, StructureSolid& solid) {
    GmshModel model("structure");
    const Vec2 o = prism.footprint.front();
    SurfaceMesh m = gmshCall("structure '" + s.name + "'", [&] {
        std::vector<int> pts, lines;
        for (const Vec2& q : prism.footprint) pts.push_back(gmsh::model::occ::addPoint(q.x - o.x, q.y - o.y, prism.baseZ));
        for (std::size_t i = 0; i < pts.size(); ++i)
            lines.push_back(gmsh::model::occ::addLine(pts[i], pts[(i + 1) % pts.size()]));
        const int face = gmsh::model::occ::addPlaneSurface({gmsh::model::occ::addCurveLoop(lines)});
        gmsh::vectorpair extruded;
        gmsh::model::occ::extrude({{2, face}}, 0, 0, prism.topZ - prism.baseZ, extruded);
        gmsh::model::occ::synchronize();
        const auto vol = std::find_if(extruded.begin(), extruded.end(), [](const auto& dt) { return dt.first == 3; });
        if (vol == extruded.end()) throw std::runtime_error("extrusion made no solid");
        gmsh::model::occ::getMass(2, face, solid.footprintArea);
        gmsh::model::occ::getMass(3, vol->second, solid.volume);

        gmsh::option::setNumber("Mesh.MeshSizeExtendFromBoundary", 1);
        gmsh::option::setNumber("Mesh.MeshSizeFromPoints", 0);
        gmsh::option::setNumber("Mesh.MeshSizeFromCurvature", 0);
        gmsh::option::setNumber("Mesh.MeshSizeMin", 0);
        gmsh::option::setNumber("Mesh.MeshSizeMax", edgeLength);
        gmsh::option::setNumber("Mesh.Algorithm", 6);  // Frontal-Delaunay: good shapes on small faces
        gmsh::option::setNumber("Mesh.RecombineAll", 0);
        gmsh::model::mesh::generate(2);
        return extractTriangles();
    });
    for (auto& n : m.nodes) {
        n[0] += o.x;
        n[1] += o.y;
    }
    const int part = m.addPart(s.name);
    m.trianglePart.assign(m.triangles.size(), part);
    if (!orientOutward(m, part))
        throw std::runtime_error(fmt::format("structure '{}': gmsh produced an open boundary mesh", s.name));
    return m;
}

}  // namespace

std::vector<StructureSolid> meshStructures(const std::vector<StructureSpec>& specs, const Heightfield& dem,
                                           double edgeLength, SurfaceMesh& out) {
    if (!(edgeLength > 0) || !std::isfinite(edgeLength))
        throw InputError(fmt::format("structures: edge length must be > 0 m (got {})", edgeLength));
    // Check every structure before meshing any, and touch `out` only at the end.
    std::set<std::string> names;
    std::vector<Prism> prisms;
    for (std::size_t k = 0; k < specs.size(); ++k) {
        const StructureSpec& s = specs[k];
        if (s.name.empty()) throw InputError(fmt::format("structure #{}: the name is empty", k + 1));
        if (!names.insert(s.name).second || out.partIndex(s.name) >= 0)
            fail(s, "the name is used twice (part names must be unique)");
        if (!(s.height > 0) || !std::isfinite(s.height)) fail(s, fmt::format("height must be > 0 m (got {})", s.height));
        prisms.push_back(s.kind == StructureSpec::Kind::Wall ? planWall(s, dem) : planBlock(s, dem));
    }
    GmshSession session;
    std::vector<StructureSolid> solids;
    SurfaceMesh meshes;
    for (std::size_t k = 0; k < specs.size(); ++k) {
        StructureSolid solid{specs[k].name, prisms[k].baseZ, prisms[k].topZ, 0, 0};
        meshes.append(meshPrism(specs[k], prisms[k], edgeLength, solid));
        solids.push_back(solid);
    }
    out.append(meshes);
    return solids;
}

}  // namespace sabo::mesh
