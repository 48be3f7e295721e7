#include "mesh/TerrainMesh.hpp"

#include "mesh/Gmsh.hpp"
#include "mesh/GmshMeshData.hpp"
#include "mesh/PolylineDistance.hpp"
#include "mesh/ValidOutline.hpp"
#include "core/Error.hpp"

#include <gmsh.h>

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <optional>

namespace sabo::mesh {
namespace {

void validate(const TerrainMeshOptions& o) {
    auto bad = [](const char* key, double v, const char* expected) {
        throw InputError(fmt::format("terrain mesh: {} must be {} (got {})", key, expected, v));
    };
    if (!(o.edgeLength > 0) || !std::isfinite(o.edgeLength)) bad("edge length", o.edgeLength, "> 0");
    if (!(o.farEdgeLength >= 0) || !std::isfinite(o.farEdgeLength))
        bad("far edge length", o.farEdgeLength, ">= 0 (0 = uniform)");
    if (!o.flowPath.empty() && o.farEdgeLength > 0 && !(o.flowPathWidth > 0))
        bad("flow path width", o.flowPathWidth, "> 0 when a far edge length is set");
}

bool graded(const TerrainMeshOptions& o) { return !o.flowPath.empty() && o.farEdgeLength > 0; }

// Removes the global size callback however meshing ends.
struct SizeCallbackGuard {
    ~SizeCallbackGuard() {
        try {
            gmsh::model::mesh::removeSizeCallback();
        } catch (...) {
        }
    }
};

}  // namespace

double terrainEdgeLength(const TerrainMeshOptions& o, double distance) {
    if (!graded(o) || distance <= o.flowPathWidth) return o.edgeLength;
    const double t = std::min(1.0, (distance - o.flowPathWidth) / o.flowPathWidth);
    return o.edgeLength + t * (o.farEdgeLength - o.edgeLength);
}

SurfaceMesh meshTerrain(const Heightfield& dem, const TerrainMeshOptions& options) {
    validate(options);
    const std::vector<OutlinePolygon> outline = validOutline(dem);
    if (outline.empty()) throw InputError("terrain mesh: the DEM has no valid cells");
    // A uniform fine size over a large DEM is an easy mistake that would run for
    // hours: an equilateral triangle of edge h covers sqrt(3)/4 h^2.
    const double finest = graded(options) ? std::min(options.edgeLength, options.farEdgeLength) : options.edgeLength;
    const double coarsest = graded(options) ? std::max(options.edgeLength, options.farEdgeLength) : finest;
    const double minTriangles = dem.validArea() / (std::sqrt(3.0) / 4 * coarsest * coarsest);
    if (minTriangles > 5e7)
        throw InputError(fmt::format("terrain mesh: edge length {} m over {:.0f} m2 would give more than {:.0f} "
                                     "triangles; use a larger edge length",
                                     coarsest, dem.validArea(), minTriangles));

    // Local coordinates: the 2D mesher works near the origin.
    const Vec2 origin{dem.grid().xmin, dem.grid().ymin()};
    std::optional<PolylineDistance> distance;
    if (graded(options)) distance.emplace(options.flowPath, 2 * options.flowPathWidth);

    GmshSession session;
    GmshModel model("terrain");
    gmshCall("terrain outline", [&] {
        for (const OutlinePolygon& poly : outline) {
            std::vector<int> loops;
            auto addRing = [&](const Ring& ring) {
                std::vector<int> pts, lines;
                for (const Vec2& p : ring) pts.push_back(gmsh::model::geo::addPoint(p.x - origin.x, p.y - origin.y, 0));
                for (std::size_t i = 0; i < pts.size(); ++i)
                    lines.push_back(gmsh::model::geo::addLine(pts[i], pts[(i + 1) % pts.size()]));
                loops.push_back(gmsh::model::geo::addCurveLoop(lines));
            };
            addRing(poly.outer);
            for (const Ring& h : poly.holes) addRing(h);
            gmsh::model::geo::addPlaneSurface(loops);
        }
        gmsh::model::geo::synchronize();
    });

    gmshCall("terrain meshing", [&] {
        // Sizes come from the callback alone (not from outline points or the
        // short outline segments), so the size field is what the user set.
        gmsh::option::setNumber("Mesh.MeshSizeExtendFromBoundary", 0);
        gmsh::option::setNumber("Mesh.MeshSizeFromPoints", 0);
        gmsh::option::setNumber("Mesh.MeshSizeFromCurvature", 0);
        gmsh::option::setNumber("Mesh.MeshSizeMin", 0);
        gmsh::option::setNumber("Mesh.MeshSizeMax", coarsest);
        gmsh::option::setNumber("Mesh.Algorithm", 5);  // Delaunay: fastest for large planar meshes
        gmsh::option::setNumber("Mesh.RecombineAll", 0);
        SizeCallbackGuard guard;
        gmsh::model::mesh::setSizeCallback([&](int, int, double x, double y, double) {
            return distance ? terrainEdgeLength(options, (*distance)({x + origin.x, y + origin.y}))
                            : options.edgeLength;
        });
        gmsh::model::mesh::generate(2);
    });

    SurfaceMesh mesh = gmshCall("terrain mesh extraction", [] { return extractTriangles(); });
    const int part = mesh.addPart("terrain");
    mesh.trianglePart.assign(mesh.triangles.size(), part);
    for (auto& n : mesh.nodes) {
        n[0] += origin.x;
        n[1] += origin.y;
        const auto z = dem.ground(n[0], n[1]);
        if (!z) throw std::logic_error(fmt::format("meshTerrain: node ({}, {}) has no ground elevation", n[0], n[1]));
        n[2] = *z;
    }
    for (auto& t : mesh.triangles) {  // counter-clockwise from above: normals up
        const auto &a = mesh.nodes[t[0]], &b = mesh.nodes[t[1]], &c = mesh.nodes[t[2]];
        if ((b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]) < 0) std::swap(t[1], t[2]);
    }
    return mesh;
}

}  // namespace sabo::mesh
