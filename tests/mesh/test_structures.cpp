// Check dams and buildings as closed solids over a known ground, and the MSH 4.1
// round trip of what build-terrain writes.
#include "mesh/Structures.hpp"
#include "mesh/SurfaceMesh.hpp"
#include "core/Error.hpp"

#include "SyntheticDem.hpp"
#include "TestSupport.hpp"

#include <catch2/catch.hpp>

#include <algorithm>

#include <omp.h>

using namespace sabo;
using namespace sabo::mesh;

namespace {

constexpr double X0 = 552000, Y0 = 3141000;  // UTM-like, as in real cases

// Inclined plane z = 100 + 0.1 (x - X0) + 0.05 (y - Y0) on 1 m cells over 100 x 100 m.
double ground(double x, double y) { return 100 + 0.1 * (x - X0) + 0.05 * (y - Y0); }

Heightfield planeDem() { return test::functionDem(X0, Y0 + 100, 1, 100, ground); }

StructureSpec wall(std::vector<Vec2> crest, double thickness, double height) {
    StructureSpec s;
    s.name = "check_dam";
    s.kind = StructureSpec::Kind::Wall;
    s.crestLine = std::move(crest);
    s.thickness = thickness;
    s.height = height;
    return s;
}

StructureSpec block(const std::string& name, Ring footprint, double height) {
    StructureSpec s;
    s.name = name;
    s.kind = StructureSpec::Kind::Block;
    s.footprint = std::move(footprint);
    s.height = height;
    return s;
}

}  // namespace

TEST_CASE("a straight dam is a closed wall of crest length x thickness x height from the lowest ground",
          "[mesh][structures]") {
    const Heightfield dem = planeDem();
    // Crest across the slope from (20, 50) to (40, 50): lowest ground at its west end.
    SurfaceMesh out;
    const auto solids = meshStructures({wall({{X0 + 20, Y0 + 50}, {X0 + 40, Y0 + 50}}, 2.5, 2.0)}, dem, 1.0, out);
    REQUIRE(solids.size() == 1);
    const auto& s = solids[0];
    CHECK(s.baseZ == Approx(ground(X0 + 20, Y0 + 50)).margin(1e-4));
    CHECK(s.topZ - s.baseZ == Approx(2.0).margin(1e-9));
    CHECK(s.footprintArea == Approx(20 * 2.5).epsilon(1e-9));
    CHECK(s.volume == Approx(20 * 2.5 * 2.0).epsilon(1e-9));
    const int p = out.partIndex("check_dam");
    REQUIRE(p >= 0);
    CHECK(out.isClosed(p));
    CHECK(out.enclosedVolume(p) == Approx(100.0).epsilon(1e-6));
    // Every node within the solid's box, no node below the base.
    for (const auto& n : out.nodes) CHECK(n[2] >= s.baseZ - 1e-6);
}

TEST_CASE("a bent dam keeps length x thickness with mitred joints", "[mesh][structures]") {
    const Heightfield dem = planeDem();
    SurfaceMesh out;
    const std::vector<Vec2> crest = {{X0 + 20, Y0 + 30}, {X0 + 40, Y0 + 40}, {X0 + 60, Y0 + 30}};
    const double length = 2 * std::hypot(20.0, 10.0);
    const auto solids = meshStructures({wall(crest, 3.0, 4.0)}, dem, 1.0, out);
    CHECK(solids[0].footprintArea == Approx(length * 3.0).epsilon(1e-9));
    CHECK(solids[0].volume == Approx(length * 3.0 * 4.0).epsilon(1e-9));
    const int p = out.partIndex("check_dam");
    CHECK(out.isClosed(p));
    CHECK(out.enclosedVolume(p) == Approx(length * 12.0).epsilon(1e-6));
}

TEST_CASE("a building rises from its lowest ground to its height above the highest ground", "[mesh][structures]") {
    const Heightfield dem = planeDem();
    SurfaceMesh out;
    const Ring footprint = {{X0 + 60, Y0 + 60}, {X0 + 72, Y0 + 60}, {X0 + 72, Y0 + 70}, {X0 + 60, Y0 + 70}};
    const auto solids = meshStructures({block("house", footprint, 6.0)}, dem, 1.0, out);
    const auto& s = solids[0];
    // On a plane the extremes are at the footprint's corners.
    CHECK(s.baseZ == Approx(ground(X0 + 60, Y0 + 60)).margin(1e-4));
    CHECK(s.topZ == Approx(ground(X0 + 72, Y0 + 70) + 6.0).margin(1e-4));
    CHECK(s.footprintArea == Approx(120.0).epsilon(1e-9));
    CHECK(s.volume == Approx(120.0 * (s.topZ - s.baseZ)).epsilon(1e-9));
    const int p = out.partIndex("house");
    CHECK(out.isClosed(p));
    CHECK(out.enclosedVolume(p) == Approx(s.volume).epsilon(1e-6));
}

TEST_CASE("structures with bad values or off the terrain name the structure", "[mesh][structures]") {
    const Heightfield dem = planeDem();
    const Ring inside = {{X0 + 10, Y0 + 10}, {X0 + 20, Y0 + 10}, {X0 + 20, Y0 + 20}, {X0 + 10, Y0 + 20}};
    SurfaceMesh out;
    CHECK_THROWS_AS(meshStructures({block("house", inside, -1.0)}, dem, 1.0, out), InputError);
    CHECK_THROWS_WITH(meshStructures({block("house", inside, -1.0)}, dem, 1.0, out), Catch::Contains("'house'"));
    const Ring off = {{X0 + 90, Y0 + 90}, {X0 + 110, Y0 + 90}, {X0 + 110, Y0 + 95}, {X0 + 90, Y0 + 95}};
    CHECK_THROWS_WITH(meshStructures({block("shed", off, 3.0)}, dem, 1.0, out), Catch::Contains("'shed'"));
    CHECK_THROWS_WITH(meshStructures({block("a", inside, 3.0), block("a", inside, 3.0)}, dem, 1.0, out),
                      Catch::Contains("'a'"));
    CHECK_THROWS_WITH(meshStructures({wall({{X0 + 20, Y0 + 50}, {X0 + 40, Y0 + 50}}, 0.0, 2.0)}, dem, 1.0, out),
                      Catch::Contains("check_dam"));
}

TEST_CASE("MSH 4.1 round trip keeps nodes, triangles, parts and volumes", "[mesh][msh]") {
    const Heightfield dem = planeDem();
    SurfaceMesh m;
    const Ring footprint = {{X0 + 60, Y0 + 60}, {X0 + 72, Y0 + 60}, {X0 + 72, Y0 + 70}, {X0 + 60, Y0 + 70}};
    meshStructures({wall({{X0 + 20, Y0 + 50}, {X0 + 40, Y0 + 50}}, 2.5, 2.0), block("house", footprint, 6.0)}, dem,
                   1.0, m);
    test::ScratchDir dir("msh");
    writeMsh(m, dir / "s.msh");
    const SurfaceMesh r = readMsh(dir / "s.msh");
    REQUIRE(r.partNames == m.partNames);
    REQUIRE(r.triangles == m.triangles);
    REQUIRE(r.trianglePart == m.trianglePart);
    REQUIRE(r.nodes.size() == m.nodes.size());
    for (std::size_t i = 0; i < m.nodes.size(); ++i)
        for (int k = 0; k < 3; ++k)  // gmsh writes 16 significant digits: nanometres at UTM magnitudes
            CHECK(r.nodes[i][k] == Approx(m.nodes[i][k]).margin(1e-8));
    for (int p = 0; p < static_cast<int>(m.partNames.size()); ++p)
        CHECK(r.enclosedVolume(p) == Approx(m.enclosedVolume(p)).epsilon(1e-12));
    CHECK_THROWS_AS(readMsh(dir / "missing.msh"), InputError);
}

TEST_CASE("meshing with gmsh leaves the process's OpenMP thread count as it was", "[mesh][gmsh]") {
    // gmsh applies General.NumThreads = 1 through omp_set_num_threads; the solver and the
    // interpolation that run after meshing must keep their threads.
    const int before = omp_get_max_threads();
    omp_set_num_threads(3);
    const Heightfield dem = planeDem();
    SurfaceMesh out;
    meshStructures({wall({{X0 + 20, Y0 + 50}, {X0 + 40, Y0 + 50}}, 2.5, 2.0)}, dem, 1.0, out);
    CHECK(omp_get_max_threads() == 3);
    omp_set_num_threads(before);
}
