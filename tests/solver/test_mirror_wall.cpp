// The plain-double mirror operations of the vectorised image loops (PlaneSet) against
// the Eigen forms they replace in the solver's passes (same planes, same images).
#include <catch2/catch.hpp>
#include <random>

#include "solver/walls/MirrorWall.hpp"

using namespace sabo::solver;
using namespace sabo::solver::mirror_wall;

namespace {
template <int NP>
void compareWithEigenForms(const Plane* planes, std::mt19937& rng) {
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    PlaneSet<NP> set;
    for (int k = 0; k < NP; ++k) set.n[k] = {planes[k].n.x(), planes[k].n.y(), planes[k].n.z()}, set.d[k] = planes[k].d;
    const unsigned mask = (1u << NP) - 1u;
    int inFront = 0;
    for (int trial = 0; trial < 500; ++trial) {
        const Vec3 xij(u(rng), u(rng), u(rng)), v(u(rng), u(rng), u(rng));
        const Sym3 s{u(rng), u(rng), u(rng), u(rng), u(rng), u(rng)};
        Vec3 xi = Vec3::Zero(), shift = Vec3::Zero();  // image() leaves them unset behind a plane
        const bool expected = image(planes, mask, xij, xi, shift);
        Xyz xim, shiftXyz;
        REQUIRE(image(set, Xyz{xij.x(), xij.y(), xij.z()}, xim, shiftXyz) == expected);
        if (expected) {
            ++inFront;
            CHECK(Vec3(xim.x, xim.y, xim.z).isApprox(xi, 1e-12));
            CHECK((Vec3(shiftXyz.x, shiftXyz.y, shiftXyz.z) - shift).norm() < 1e-12);
        }
        const Xyz rv = reflect(Xyz{v.x(), v.y(), v.z()}, set);
        CHECK((Vec3(rv.x, rv.y, rv.z) - reflect(v, planes, mask)).norm() < 1e-12);
        CHECK((reflect(s, set).matrix() - reflect(s, planes, mask).matrix()).norm() < 1e-12);
    }
    CHECK(inFront > 50);  // both outcomes exercised
    CHECK(inFront < 450);
}
}  // namespace

TEST_CASE("plane-set mirror images and reflections equal the per-mask forms", "[mirror]") {
    std::mt19937 rng(23);
    const Vec3 a = Vec3(0.3, -0.5, 0.8).normalized();
    const Vec3 b = a.cross(Vec3(1, 0, 0)).normalized();  // orthogonal to a
    const Vec3 c = a.cross(b);                           // orthogonal to both
    const Plane planes[3] = {{a, 0.2}, {b, 0.05}, {c, 0.4}};
    compareWithEigenForms<1>(planes, rng);
    compareWithEigenForms<2>(planes, rng);
    compareWithEigenForms<3>(planes, rng);
    // Within orthogonalTolerance but not exactly orthogonal: the reflections do not
    // commute, so the order (ascending plane index) must match too.
    const Plane skew[2] = {{a, 0.1}, {(b + 0.04 * a).normalized(), 0.3}};
    compareWithEigenForms<2>(skew, rng);
}
