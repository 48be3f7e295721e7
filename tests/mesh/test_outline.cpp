// Geometry helpers of the terrain mesher: the valid-area outline, the ground
// surface over the whole valid area, and distance to a polyline.
#include "mesh/Footprint.hpp"
#include "mesh/PolylineDistance.hpp"
#include "mesh/ValidOutline.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <random>

using namespace sabo;
using namespace sabo::mesh;

namespace {

Heightfield grid(int nx, int ny, double cell, double xmin = 1000, double ymax = 5000) {
    GridSpec g;
    g.xmin = xmin;
    g.ymax = ymax;
    g.cell = cell;
    g.nx = nx;
    g.ny = ny;
    return Heightfield(g, Crs{});
}

double outlineArea(const std::vector<OutlinePolygon>& polys, int& outers, int& holes) {
    double a = 0;
    outers = holes = 0;
    for (const auto& p : polys) {
        a += signedArea(p.outer);
        ++outers;
        for (const auto& h : p.holes) a += signedArea(h), ++holes;
    }
    return a;
}

}  // namespace

TEST_CASE("outline area equals the valid area up to the corner-cut rule", "[mesh][outline]") {
    // Random masks: islands, holes, corner-touching cells. Each ring's corner
    // cuts leave exactly -0.5 cell^2 (outer) or +0.5 cell^2 (hole).
    std::mt19937 rng(42);
    for (int trial = 0; trial < 30; ++trial) {
        const double cell = 0.5 + trial * 0.1;
        Heightfield dem = grid(23, 17, cell);
        const double pValid = 0.35 + 0.02 * trial;
        for (int j = 0; j < dem.ny(); ++j)
            for (int i = 0; i < dem.nx(); ++i)
                if (std::uniform_real_distribution<>(0, 1)(rng) < pValid) dem.at(i, j) = 1.0f;
        const auto polys = validOutline(dem);
        int outers = 0, holes = 0;
        const double area = outlineArea(polys, outers, holes);
        const double expected = dem.validArea() + 0.5 * cell * cell * (holes - outers);
        INFO("trial " << trial << ": " << outers << " outer rings, " << holes << " holes");
        CHECK(area == Approx(expected).epsilon(1e-10));  // round-off of shoelace sums at 1e3-1e4 m
        for (const auto& p : polys) {
            CHECK(signedArea(p.outer) > 0);
            CHECK(ringIsSimple(p.outer));
            for (const auto& h : p.holes) {
                CHECK(signedArea(h) < 0);
                CHECK(ringIsSimple(h));
                CHECK(insideRing(p.outer, h.front()));
            }
        }
    }
}

TEST_CASE("corner-touching cells give separate rings and a staircase one line", "[mesh][outline]") {
    Heightfield checker = grid(2, 2, 1.0);
    checker.at(0, 0) = 1;  // NW and SE valid, touching at the centre
    checker.at(1, 1) = 1;
    const auto polys = validOutline(checker);
    REQUIRE(polys.size() == 2);
    for (const auto& p : polys) {
        CHECK(p.outer.size() == 4);  // a diamond through the cell's edge midpoints
        CHECK(signedArea(p.outer) == Approx(0.5));
        CHECK(p.holes.empty());
    }
    // A 45-degree staircase (lower triangle of a square): the cut outline is a
    // hexagon: two points per cut convex corner, the 45-degree side a single segment.
    Heightfield stairs = grid(10, 10, 1.0);
    for (int j = 0; j < 10; ++j)
        for (int i = 0; i <= j; ++i) stairs.at(i, j) = 1;
    const auto s = validOutline(stairs);
    REQUIRE(s.size() == 1);
    CHECK(s[0].outer.size() == 6);  // three cut corners; the diagonal is one segment
    CHECK(signedArea(s[0].outer) == Approx(stairs.validArea() - 0.5));
}

TEST_CASE("ground elevation equals sample where defined and extends it continuously", "[mesh][dem]") {
    Heightfield dem = grid(12, 9, 2.0);
    for (int j = 0; j < dem.ny(); ++j)
        for (int i = 0; i < dem.nx(); ++i) dem.at(i, j) = static_cast<float>(std::sin(0.7 * i) + 0.3 * j * j);
    for (int j = 3; j < 6; ++j)
        for (int i = 4; i < 8; ++i) dem.at(i, j) = NAN;
    std::mt19937 rng(3);
    const GridSpec& g = dem.grid();
    std::uniform_real_distribution<> ux(g.xmin, g.xmax()), uy(g.ymin(), g.ymax);
    int compared = 0, banded = 0;
    for (int k = 0; k < 20000; ++k) {
        const Vec2 p{ux(rng), uy(rng)};
        const auto s = dem.sample(p.x, p.y);
        const auto z = dem.ground(p.x, p.y);
        if (s) {
            REQUIRE(z);
            CHECK(std::abs(*z - *s) < 1e-9);
            ++compared;
        }
        if (dem.inValidCell(p.x, p.y)) {
            REQUIRE(z);  // defined over the whole valid area, band included
            if (!s) ++banded;
            // Continuity: a 1e-6 m step changes z by at most slope * step.
            const auto z2 = dem.ground(p.x + 1e-6, p.y - 1e-6);
            REQUIRE(z2);
            CHECK(std::abs(*z2 - *z) < 1e-4);
        }
    }
    CHECK(compared > 1000);
    CHECK(banded > 100);
    CHECK_FALSE(dem.ground(g.xmin - 1, g.ymax));
    CHECK_FALSE(dem.inValidCell(g.centreX(5), g.centreY(4)));  // nodata cell
    CHECK(dem.inValidCell(g.xmin + 4 * g.cell, g.ymax - 3 * g.cell));  // corner shared with a valid cell
}

TEST_CASE("polyline distance matches brute force within the cut-off", "[mesh][distance]") {
    std::mt19937 rng(11);
    std::uniform_real_distribution<> u(-300, 300);
    std::vector<Vec2> line;
    for (int k = 0; k < 40; ++k) line.push_back({-400 + 20.0 * k + u(rng) * 0.05, 30 * std::sin(0.3 * k)});
    const double cutoff = 45;
    const PolylineDistance dist(line, cutoff);
    int inside = 0;
    for (int k = 0; k < 20000; ++k) {
        const Vec2 p{u(rng) * 1.5, u(rng) * 0.4};
        double brute = INFINITY;
        for (std::size_t s = 0; s + 1 < line.size(); ++s) brute = std::min(brute, segmentDistance(p, line[s], line[s + 1]));
        const double d = dist(p);
        if (brute <= cutoff) {
            ++inside;
            CHECK(d == Approx(brute).margin(1e-12));
        } else {
            CHECK(d > cutoff);
        }
    }
    CHECK(inside > 2000);
    const PolylineDistance point({{5, 5}}, 10);
    CHECK(point({8, 9}) == Approx(5));
}

TEST_CASE("wall footprint area is crest length times thickness", "[mesh][footprint]") {
    const std::vector<Vec2> straight{{0, 0}, {30, 0}};
    const Ring r = wallFootprint(straight, 3);
    CHECK(signedArea(r) == Approx(90).epsilon(1e-14));
    // A bent crest (mitred joints): still length x thickness, exactly.
    const std::vector<Vec2> bent{{0, 0}, {20, 0}, {35, 10}, {40, 30}};
    const Ring b = wallFootprint(bent, 2.5);
    CHECK(ringIsSimple(b));
    CHECK(signedArea(b) == Approx(polylineLength(bent) * 2.5).epsilon(1e-12));
    CHECK_THROWS_AS(wallFootprint({{0, 0}, {10, 0}, {0, 0.5}}, 1), std::invalid_argument);  // turns back
    CHECK_THROWS_AS(wallFootprint({{0, 0}, {0, 0}}, 1), std::invalid_argument);
    CHECK_THROWS_AS(wallFootprint({{0, 0}, {1, 0}, {1.2, 1}, {0.2, 1.2}}, 3), std::invalid_argument);  // self-crossing
}
