// Terrain shells on synthetic DEMs: vertices on the surface, plan area equal to
// the valid area, normals up, a conforming mesh with the right topology, and
// real refinement along the flow path.
#include "mesh/TerrainMesh.hpp"
#include "mesh/ValidOutline.hpp"
#include "core/Error.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <cstdint>
#include <functional>
#include <map>

using namespace sabo;
using namespace sabo::mesh;

namespace {

Heightfield makeDem(int nx, int ny, double cell, const std::function<double(double, double)>& z,
                    const std::function<bool(double, double)>& valid = {}) {
    GridSpec g;
    g.xmin = 512000;  // UTM-like coordinates, as in real cases
    g.ymax = 3710000;
    g.cell = cell;
    g.nx = nx;
    g.ny = ny;
    Heightfield dem(g, Crs{});
    for (int j = 0; j < ny; ++j)
        for (int i = 0; i < nx; ++i) {
            const double x = g.centreX(i) - g.xmin, y = g.centreY(j) - g.ymin();
            if (!valid || valid(x, y)) dem.at(i, j) = static_cast<float>(z(x, y));
        }
    return dem;
}

struct EdgeStats {
    double sum = 0;
    int count = 0;
    double mean() const { return count ? sum / count : NAN; }
};

// Plan-view edge lengths, binned by the distance of the edge midpoint to the path.
void edgeLengthsByDistance(const SurfaceMesh& m, const std::function<double(double, double)>& dist, double nearMax,
                           double farMin, EdgeStats& nearS, EdgeStats& farS) {
    for (const auto& t : m.triangles)
        for (int e = 0; e < 3; ++e) {
            const auto &a = m.nodes[t[e]], &b = m.nodes[t[(e + 1) % 3]];
            const double len = std::hypot(b[0] - a[0], b[1] - a[1]);
            const double d = dist(0.5 * (a[0] + b[0]), 0.5 * (a[1] + b[1]));
            if (d < nearMax) nearS.sum += len, ++nearS.count;
            if (d > farMin) farS.sum += len, ++farS.count;
        }
}

// Euler characteristic V - E + F of the mesh, and whether every edge has at
// most two triangles (a conforming 2-manifold with boundary).
int eulerCharacteristic(const SurfaceMesh& m, bool& manifold) {
    std::map<std::pair<int, int>, int> edges;
    for (const auto& t : m.triangles)
        for (int e = 0; e < 3; ++e) ++edges[std::minmax(t[e], t[(e + 1) % 3])];
    manifold = true;
    for (const auto& [k, n] : edges) manifold = manifold && n <= 2;
    return static_cast<int>(m.nodes.size()) - static_cast<int>(edges.size()) + static_cast<int>(m.triangles.size());
}

void checkNormalsUp(const SurfaceMesh& m) {
    std::size_t down = 0;
    for (std::size_t t = 0; t < m.triangles.size(); ++t) down += m.normal(t)[2] <= 0;
    CHECK(down == 0);
}

}  // namespace

TEST_CASE("terrain mesh of a plane lies on the plane and covers the grid", "[mesh][terrain]") {
    auto plane = [](double x, double y) { return 100 + 0.2 * x - 0.05 * y; };
    const Heightfield dem = makeDem(60, 40, 2.0, plane);
    TerrainMeshOptions o;
    o.edgeLength = 5;
    const SurfaceMesh m = meshTerrain(dem, o);
    REQUIRE(m.partNames == std::vector<std::string>{"terrain"});
    REQUIRE(m.trianglePart.size() == m.triangles.size());
    double worst = 0;
    for (const auto& n : m.nodes)  // the band too: a plane extrapolates exactly
        worst = std::max(worst, std::abs(n[2] - plane(n[0] - dem.grid().xmin, n[1] - dem.grid().ymin())));
    INFO("max |z - plane| = " << worst);
    // Extrapolation in the half-cell band is constant (not planar) across the edge.
    const double bandSlack = 0.2 * 1.0 + 0.05 * 1.0;  // slope x half-cell, both axes
    CHECK(worst <= bandSlack + 1e-6);
    // Only the four grid corners are cut (1/8 cell^2 each).
    const double expected = dem.validArea() - 0.5 * dem.cell() * dem.cell();
    INFO("plan area " << m.planArea(0) << " m2, valid area " << dem.validArea() << " m2");
    CHECK(m.planArea(0) == Approx(expected).epsilon(1e-9));
    checkNormalsUp(m);
    bool manifold = false;
    CHECK(eulerCharacteristic(m, manifold) == 1);  // a disk
    CHECK(manifold);
}

TEST_CASE("terrain mesh of a paraboloid with a nodata region", "[mesh][terrain]") {
    // Paraboloid bowl, a circular nodata hole, a nodata notch cut into the east
    // side and a small valid island inside the hole.
    auto bowl = [](double x, double y) { return 50 + 0.002 * ((x - 80) * (x - 80) + 2 * (y - 60) * (y - 60)); };
    auto valid = [](double x, double y) {
        const double r2 = (x - 70) * (x - 70) + (y - 55) * (y - 55);
        if (r2 < 4 * 4) return true;  // island
        if (r2 < 25 * 25) return false;
        return !(x > 140 && std::abs(y - 60) < 12);
    };
    const Heightfield dem = makeDem(160, 120, 1.0, bowl, valid);
    TerrainMeshOptions o;
    o.edgeLength = 3;
    const SurfaceMesh m = meshTerrain(dem, o);

    double worst = 0;
    int compared = 0;
    for (const auto& n : m.nodes) {
        const auto s = dem.sample(n[0], n[1]);
        const auto g = dem.ground(n[0], n[1]);
        REQUIRE(g);
        CHECK(n[2] == *g);
        if (s) worst = std::max(worst, std::abs(n[2] - *s)), ++compared;
    }
    INFO(compared << " of " << m.nodes.size() << " nodes where sample() is defined; max |z - sample| = " << worst);
    CHECK(worst < 1e-9);
    CHECK(compared > 0.8 * m.nodes.size());

    // Outer ring and island lose 0.5 cell^2 each, the hole gains 0.5: -0.5 net.
    const double planArea = m.planArea(0), validArea = dem.validArea();
    const double rel = std::abs(planArea - validArea) / validArea;
    INFO("plan area " << planArea << " m2 vs valid area " << validArea << " m2 (relative " << rel << ")");
    CHECK(std::abs(planArea - validArea) <= 0.5 * 3 + 1e-6);
    CHECK(rel < 1e-3);
    checkNormalsUp(m);
    // No triangle reaches into the hole: every centroid is within half a cell of a valid cell.
    for (const auto& t : m.triangles) {
        const double cx = (m.nodes[t[0]][0] + m.nodes[t[1]][0] + m.nodes[t[2]][0]) / 3;
        const double cy = (m.nodes[t[0]][1] + m.nodes[t[1]][1] + m.nodes[t[2]][1]) / 3;
        bool near = false;
        for (double dx : {-0.5, 0.0, 0.5})
            for (double dy : {-0.5, 0.0, 0.5}) near = near || dem.inValidCell(cx + dx, cy + dy);
        REQUIRE(near);
    }
    bool manifold = false;
    // Two disks (main area with its hole is an annulus, chi 0; the island a disk, chi 1).
    CHECK(eulerCharacteristic(m, manifold) == 1);
    CHECK(manifold);
}

TEST_CASE("terrain mesh refines along the flow path", "[mesh][terrain]") {
    const Heightfield dem = makeDem(300, 200, 1.0, [](double x, double) { return 200 - 0.1 * x; });
    TerrainMeshOptions o;
    o.edgeLength = 2;
    o.farEdgeLength = 8;
    o.flowPathWidth = 20;
    const double x0 = dem.grid().xmin, y0 = dem.grid().ymin();
    o.flowPath = {{x0 + 10, y0 + 100}, {x0 + 150, y0 + 110}, {x0 + 290, y0 + 90}};
    const SurfaceMesh m = meshTerrain(dem, o);
    auto dist = [&](double x, double y) {
        double d = INFINITY;
        for (std::size_t s = 0; s + 1 < o.flowPath.size(); ++s) {
            const Vec2 a = o.flowPath[s], b = o.flowPath[s + 1], p{x, y};
            const double t = std::clamp(dot(p - a, b - a) / dot(b - a, b - a), 0.0, 1.0);
            d = std::min(d, norm(p - (a + t * (b - a))));
        }
        return d;
    };
    EdgeStats nearS, farS;
    edgeLengthsByDistance(m, dist, o.flowPathWidth - 4, 2 * o.flowPathWidth + 8, nearS, farS);
    INFO("mean edge near the path " << nearS.mean() << " m (" << nearS.count << " edges), far "
                                    << farS.mean() << " m (" << farS.count << " edges)");
    CHECK(nearS.mean() == Approx(o.edgeLength).epsilon(0.25));
    CHECK(farS.mean() == Approx(o.farEdgeLength).epsilon(0.25));
    CHECK(nearS.mean() < 0.5 * farS.mean());
    CHECK(m.planArea(0) == Approx(dem.validArea() - 0.5).epsilon(1e-9));
    checkNormalsUp(m);

    // Deterministic: the same input gives the same mesh.
    const SurfaceMesh again = meshTerrain(dem, o);
    CHECK(again.nodes == m.nodes);
    CHECK(again.triangles == m.triangles);
}

TEST_CASE("terrain edge length grows linearly from the path", "[mesh][terrain]") {
    TerrainMeshOptions o;
    o.edgeLength = 2;
    o.farEdgeLength = 6;
    o.flowPathWidth = 60;
    o.flowPath = {{0, 0}, {1, 0}};
    CHECK(terrainEdgeLength(o, 0) == 2);
    CHECK(terrainEdgeLength(o, 60) == 2);
    CHECK(terrainEdgeLength(o, 90) == Approx(4));
    CHECK(terrainEdgeLength(o, 120) == Approx(6));
    CHECK(terrainEdgeLength(o, 1e6) == Approx(6));
    o.flowPath.clear();
    CHECK(terrainEdgeLength(o, 1e6) == 2);  // no path: uniform
}

TEST_CASE("terrain mesh rejects bad options and empty DEMs", "[mesh][terrain]") {
    const Heightfield dem = makeDem(10, 10, 1.0, [](double, double) { return 0.0; });
    TerrainMeshOptions o;
    o.edgeLength = 0;
    CHECK_THROWS_AS(meshTerrain(dem, o), InputError);
    o.edgeLength = 1;
    o.farEdgeLength = -1;
    CHECK_THROWS_AS(meshTerrain(dem, o), InputError);
    const Heightfield empty = makeDem(10, 10, 1.0, [](double, double) { return 0.0; },
                                      [](double, double) { return false; });
    CHECK_THROWS_WITH(meshTerrain(empty, TerrainMeshOptions{}), Catch::Contains("no valid cells"));
}

TEST_CASE("terrain mesh of an 820 x 660 m, 1 m-cell DEM at 2 m / 6 m", "[mesh][terrain]") {
    // Valley-like surface on the Yohutagawa extent, with an irregular valid area
    // (an ellipse) and a sinuous thalweg.
    auto valley = [](double x, double y) { return 230 - 0.22 * x + 0.0008 * (y - 330) * (y - 330); };
    auto inside = [](double x, double y) {
        const double u = (x - 410) / 405, v = (y - 330) / 325;
        return u * u + v * v <= 1;
    };
    const Heightfield dem = makeDem(820, 660, 1.0, valley, inside);
    TerrainMeshOptions o;
    o.edgeLength = 2;
    o.farEdgeLength = 6;
    o.flowPathWidth = 60;
    for (int k = 0; k <= 20; ++k)
        o.flowPath.push_back({dem.grid().xmin + 20 + 39 * k, dem.grid().ymin() + 330 + 60 * std::sin(0.5 * k)});
    const SurfaceMesh m = meshTerrain(dem, o);
    const double rel = std::abs(m.planArea(0) - dem.validArea()) / dem.validArea();
    WARN("820 x 660 m DEM at 2 m / 6 m: " << m.nodes.size() << " nodes, " << m.triangles.size()
                                          << " triangles, plan area " << m.planArea(0) << " m2 vs valid "
                                          << dem.validArea() << " m2 (relative " << rel << ")");
    CHECK(rel < 1e-5);
    checkNormalsUp(m);
}
