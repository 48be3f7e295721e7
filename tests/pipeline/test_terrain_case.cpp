// Setting up a terrain case from build-terrain's outputs: seeded volumes, the bed lowered
// under the sediment, nothing inside a wall, local coordinates, scenarios.
#include "pipeline/rigid/Surfaces.hpp"
#include "pipeline/simulate/TerrainCase.hpp"
#include "solver/walls/RigidSurface.hpp"
#include "core/Error.hpp"

#include "SyntheticCase.hpp"

#include <catch2/catch.hpp>

#include <iostream>

using namespace sabo;
using namespace sabo::test;

namespace {

// Runs build-terrain once on the synthetic valley into dir/out.
std::filesystem::path buildSynthetic(const ScratchDir& dir) {
    SyntheticCase c(dir);
    const auto file = c.write();
    const auto run = runPipeline("build-terrain --case " + file.string() + " --out " + (dir / "out").string(),
                                 dir / "build.log");
    INFO(run.output);
    REQUIRE(run.exitCode == 0);
    return dir / "out";
}

}  // namespace

TEST_CASE("a terrain case seeds the zones' volumes clear of the walls, in local coordinates", "[terrain-case]") {
    ScratchDir dir("terrain-case");
    const auto out = buildSynthetic(dir);
    TerrainCaseOptions o;
    o.particleSpacing = 1.0;
    o.grainSpacing = 1.5;
    const TerrainCase tc = loadTerrainCase(out, o);

    CHECK(tc.origin.x == tc.dem.grid().xmin);
    CHECK(tc.origin.y == tc.dem.grid().ymin());
    CHECK(tc.slurry.volume == Approx(5800).epsilon(0.01));
    REQUIRE(tc.sediments.size() == 1);
    const auto& bed = tc.sediments[0].bed;
    CHECK(bed.solidVolume == Approx(2800).epsilon(0.02));
    CHECK(tc.sediments[0].loweredNodes > 0);
    CHECK(tc.structures == std::vector<std::string>{"check_dam", "building_1"});

    // Local coordinates: everything within the DEM's extent measured from its SW corner.
    const double w = tc.dem.grid().nx * tc.dem.cell(), h = tc.dem.grid().ny * tc.dem.cell();
    for (const auto& p : tc.slurry.positions) {
        CHECK((p[0] >= 0 && p[0] <= w && p[1] >= 0 && p[1] <= h));
    }
    // Nothing inside the terrain: slurry particles at least L0/2 and grains a radius
    // above the (lowered) terrain mesh.
    {
        const int tp0 = tc.walls.partIndex("terrain");
        std::size_t down = 0;
        for (std::size_t t = 0; t < tc.walls.triangles.size(); ++t)
            if (tc.walls.trianglePart[t] == tp0 && tc.walls.normal(t)[2] <= 0) ++down;
        CHECK(down == 0);
        const auto raw = mesh::readMsh(out / "mesh" / "terrain.msh");
        std::size_t rawDown = 0;
        for (std::size_t t = 0; t < raw.triangles.size(); ++t) rawDown += raw.normal(t)[2] <= 0;
        CHECK(rawDown == 0);
    }
    const solver::RigidSurface terrain(meshPart(tc.walls, tc.walls.partIndex("terrain"), "terrain", "test"), 5.0);
    auto clearance = [&](const std::array<double, 3>& c, double radius) {
        double best = radius;
        terrain.forEachPartHit(solver::Vec3(c[0], c[1], c[2]), radius,
                               [&](const solver::SurfaceHit& hit) { best = std::min(best, hit.distance); });
        return best;
    };
    double worstSlurry = 1e9, worstGrain = 1e9;
    for (const auto& p : tc.slurry.positions) worstSlurry = std::min(worstSlurry, clearance(p, 2.0) - 0.5);
    for (std::size_t i = 0; i < bed.centres.size(); ++i)
        worstGrain = std::min(worstGrain, clearance(bed.centres[i], 2.0) - bed.radii[i]);
    std::cout << "terrain case: " << tc.slurry.positions.size() << " SPH, " << bed.centres.size()
              << " grains, bed lowered " << bed.thickness << " m at " << tc.sediments[0].loweredNodes
              << " nodes; worst clearance slurry " << worstSlurry << " m, grains " << worstGrain << " m\n";
    CHECK(worstSlurry > -1e-6);
    CHECK(worstGrain > -1e-6);
    // The lowered nodes sit the sediment thickness below the DEM.
    const int tp = tc.walls.partIndex("terrain");
    std::size_t checked = 0;
    for (std::size_t t = 0; t < tc.walls.triangles.size() && checked < 200; ++t) {
        if (tc.walls.trianglePart[t] != tp) continue;
        for (int c : tc.walls.triangles[t]) {
            const auto& n = tc.walls.nodes[c];
            const Vec2 crs{n[0] + tc.origin.x, n[1] + tc.origin.y};
            if (!insidePolygon(tc.zones.find("transfer")->rings, crs)) continue;
            CHECK(n[2] == Approx(*tc.dem.ground(crs.x, crs.y) - bed.thickness).margin(1e-3));
            ++checked;
        }
    }
    CHECK(checked > 0);
}

TEST_CASE("a terrain case scenario can remove the check dam, and names unknown structures", "[terrain-case]") {
    ScratchDir dir("terrain-case-scenario");
    const auto out = buildSynthetic(dir);
    TerrainCaseOptions o;
    o.particleSpacing = 1.5;
    o.removeStructures = {"check_dam"};
    const TerrainCase tc = loadTerrainCase(out, o);
    CHECK(tc.walls.partIndex("check_dam") < 0);
    CHECK(tc.walls.partIndex("building_1") >= 0);
    o.removeStructures = {"chek_dam"};
    CHECK_THROWS_WITH(loadTerrainCase(out, o), Catch::Contains("'chek_dam'") && Catch::Contains("check_dam"));
    CHECK_THROWS_WITH(loadTerrainCase(dir / "nowhere", o), Catch::Contains("run `pipeline build-terrain`"));
}
