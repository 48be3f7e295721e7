// Clipping structure footprints to the DEM's valid area.
#include "mesh/TerrainClip.hpp"
#include "SyntheticDem.hpp"

#include <catch2/catch.hpp>

#include <cmath>

using namespace sabo;
using namespace sabo::mesh;

namespace {

// A 40 x 30 grid of 1 m cells at (0..40, 0..30), all valid, z = x.
Heightfield plane() {
    return test::functionDem(test::grid(0, 30, 1, 40, 30), [](double x, double) { return x; });
}

}  // namespace

TEST_CASE("a footprint past the DEM edge keeps the part over valid cells, inset by half a cell", "[mesh][clip]") {
    const Heightfield dem = plane();
    // 10 x 10 m square straddling the south edge y = 0 by 4 m.
    const Ring square = {{10, -4}, {20, -4}, {20, 6}, {10, 6}};
    const auto cut = clipToValidArea(square, dem);
    REQUIRE(cut);
    // Kept: y from 0.5 (the inset) to 6 → 10 x 5.5 m.
    CHECK(cut->keptArea == Approx(55.0).epsilon(1e-9));
    CHECK(cut->lostArea == Approx(45.0).epsilon(1e-9));
    CHECK(cut->pieces == 1);
    CHECK(signedArea(cut->ring) == Approx(55.0).epsilon(1e-9));
    for (Vec2 p : cut->ring) {
        INFO(p.x << ", " << p.y);
        CHECK(dem.inValidCell(p.x, p.y));
        CHECK(dem.ground(p.x, p.y));
    }
}

TEST_CASE("a footprint around a nodata hole loses the hole's part", "[mesh][clip]") {
    Heightfield dem = plane();
    for (int j = 10; j < 20; ++j)
        for (int i = 15; i < 25; ++i) dem.at(i, j) = NAN;
    // The square covers x 12..28, y 12..16 (rows j 14..17 from the top): it crosses the
    // hole (x 15..25, y 10..20), which splits it into two pieces; the larger is kept.
    const Ring strip = {{12, 12}, {28, 12}, {28, 16}, {12, 16}};
    const auto cut = clipToValidArea(strip, dem);
    REQUIRE(cut);
    CHECK(cut->pieces == 2);
    // Each piece is 2.5 m wide (x 12..14.5 or 25.5..28; corner cutting of the hole
    // outline does not reach these straight edges) and 4 m tall.
    CHECK(cut->keptArea == Approx(10.0).epsilon(1e-6));
    CHECK(cut->lostArea == Approx(64.0 - 10.0).epsilon(1e-6));
}

TEST_CASE("a footprint wholly off the terrain has nothing to keep", "[mesh][clip]") {
    const Heightfield dem = plane();
    CHECK_FALSE(clipToValidArea({{100, 100}, {110, 100}, {110, 110}, {100, 110}}, dem));
}
