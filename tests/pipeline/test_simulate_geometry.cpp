// Rigid parts of simulate cases: closed boxes and cylinders enclose the right volume
// with outward normals (divergence theorem).
#include "pipeline/rigid/Surfaces.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>

using namespace sabo;
using solver::Vec3;

namespace {
// Sum of a.(b x c)/6: the enclosed volume, positive when the normals point outwards.
double enclosedVolume(const solver::TriangleSurface& s) {
    double v = 0;
    for (const auto& t : s.triangles) v += s.nodes[t[0]].dot(s.nodes[t[1]].cross(s.nodes[t[2]])) / 6.0;
    return v;
}
double area(const solver::TriangleSurface& s) {
    double a = 0;
    for (const auto& t : s.triangles) a += 0.5 * (s.nodes[t[1]] - s.nodes[t[0]]).cross(s.nodes[t[2]] - s.nodes[t[0]]).norm();
    return a;
}
}  // namespace

TEST_CASE("simulate geometry: closed box and cylinder, outward normals", "[simulate]") {
    const auto box = closedBox({0.9, 0.275, 0.0}, {1.02, 0.395, 0.45}, 3, "block");
    box.validate("box");
    CHECK(box.partNames == std::vector<std::string>{"block"});
    CHECK(box.triangles.size() == 12);
    CHECK(enclosedVolume(box) == Approx(0.12 * 0.12 * 0.45).epsilon(1e-12));
    CHECK(area(box) == Approx(2 * (0.12 * 0.12 + 2 * 0.12 * 0.45)).epsilon(1e-12));

    for (char axis : {'x', 'y', 'z'}) {
        INFO(axis);
        const int n = 24;
        const double r = 0.05, h = 0.3;
        const auto cyl = closedCylinder({0.3, -0.2, 0.1}, axis, r, h, n, 3, "pier");
        cyl.validate("cylinder");
        const double polygon = 0.5 * n * r * r * std::sin(2 * std::numbers::pi / n);  // inscribed n-gon
        CHECK(enclosedVolume(cyl) == Approx(polygon * h).epsilon(1e-12));
    }
    // 2D: the side only, spanning the out-of-plane y range; it encloses no volume but
    // every side facet faces away from the axis.
    const auto ring = closedCylinder({0.1, -0.01, 0.02}, 'y', 0.015, 0.02, 16, 2, "cyl");
    bool outward = true;
    for (const auto& t : ring.triangles) {
        const Vec3 a = ring.nodes[t[0]], b = ring.nodes[t[1]], c = ring.nodes[t[2]];
        const Vec3 centre = (a + b + c) / 3.0;
        const Vec3 radial(centre.x() - 0.1, 0, centre.z() - 0.02);
        outward &= (b - a).cross(c - a).dot(radial) > 0;
    }
    CHECK(outward);
}
