// SurfaceMesh measures and orientation repair on hand-built solids whose area,
// projected area and volume are known exactly.
#include "mesh/Orientation.hpp"
#include "mesh/SurfaceMesh.hpp"

#include <catch2/catch.hpp>

#include <random>

using sabo::mesh::SurfaceMesh;

namespace {

// Axis-aligned box [x0, x0+a] x [y0, y0+b] x [z0, z0+c], 12 outward triangles.
SurfaceMesh box(double x0, double y0, double z0, double a, double b, double c) {
    SurfaceMesh m;
    for (int k = 0; k < 8; ++k)
        m.nodes.push_back({x0 + (k & 1 ? a : 0), y0 + (k & 2 ? b : 0), z0 + (k & 4 ? c : 0)});
    // Quads counter-clockwise seen from outside.
    const int quads[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
    for (const auto& q : quads) {
        m.triangles.push_back({q[0], q[1], q[2]});
        m.triangles.push_back({q[0], q[2], q[3]});
    }
    m.addPart("box");
    m.trianglePart.assign(m.triangles.size(), 0);
    return m;
}

}  // namespace

TEST_CASE("box measures: area, plan area, volume, closedness", "[mesh][surface]") {
    const SurfaceMesh m = box(0, 0, 0, 2, 3, 4);
    CHECK(m.partIndex("box") == 0);
    CHECK(m.partIndex("nope") == -1);
    CHECK(m.triangleCount(0) == 12);
    CHECK(m.area(0) == Approx(2 * (2 * 3 + 2 * 4 + 3 * 4)).epsilon(1e-14));
    CHECK(m.planArea(0) == Approx(2 * 2 * 3).epsilon(1e-14));  // top + bottom; sides project to zero
    CHECK(m.isClosed(0));
    CHECK(m.enclosedVolume(0) == Approx(24).epsilon(1e-14));
    const auto n = m.normal(0);  // bottom face: outward is -z
    CHECK(n[2] == Approx(-1));
}

TEST_CASE("volume far from the origin keeps full precision", "[mesh][surface]") {
    // UTM-like coordinates: raw triple products would lose ~10 digits.
    const SurfaceMesh m = box(523456.25, 3712345.5, 120.0, 1.5, 2.5, 3.0);
    const double v = m.enclosedVolume(0);
    INFO("volume error " << v - 11.25);
    CHECK(std::abs(v - 11.25) < 1e-8);
}

TEST_CASE("open or inconsistently oriented surfaces are not closed", "[mesh][surface]") {
    SurfaceMesh open = box(0, 0, 0, 1, 1, 1);
    open.triangles.pop_back();
    open.trianglePart.pop_back();
    CHECK_FALSE(open.isClosed(0));
    SurfaceMesh flipped = box(0, 0, 0, 1, 1, 1);
    std::swap(flipped.triangles[3][1], flipped.triangles[3][2]);
    CHECK_FALSE(flipped.isClosed(0));
    CHECK_FALSE(flipped.isClosed(1));  // no such part: no triangles
}

TEST_CASE("orientOutward repairs random flips and inside-out solids", "[mesh][surface]") {
    std::mt19937 rng(7);
    for (int trial = 0; trial < 20; ++trial) {
        SurfaceMesh m = box(10, 20, 30, 1, 2, 3);
        SurfaceMesh other = box(100, 0, 0, 1, 1, 1);  // a second component in the same part
        other.partNames = {};
        other.addPart("other");
        m.append(other);
        for (auto& p : m.trianglePart) p = 0;  // one part, two components
        for (auto& t : m.triangles)
            if (rng() & 1) std::swap(t[1], t[2]);
        REQUIRE(sabo::mesh::orientOutward(m, 0));
        CHECK(m.isClosed(0));
        CHECK(m.enclosedVolume(0) == Approx(6 + 1).epsilon(1e-12));
    }
    SurfaceMesh open = box(0, 0, 0, 1, 1, 1);
    open.triangles.pop_back();
    open.trianglePart.pop_back();
    CHECK_FALSE(sabo::mesh::orientOutward(open, 0));
}

TEST_CASE("append renumbers nodes and refuses clashing part names", "[mesh][surface]") {
    SurfaceMesh a = box(0, 0, 0, 1, 1, 1);
    SurfaceMesh b = box(5, 0, 0, 2, 2, 2);
    b.partNames = {"b"};
    a.append(b);
    REQUIRE(a.partNames.size() == 2);
    CHECK(a.nodes.size() == 16);
    CHECK(a.isClosed(0));
    CHECK(a.isClosed(1));
    CHECK(a.enclosedVolume(1) == Approx(8));
    CHECK_THROWS_AS(a.append(b), std::invalid_argument);
    CHECK(a.partNames.size() == 2);  // unchanged by the failed append
}
