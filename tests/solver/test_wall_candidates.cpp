// The solver's per-particle wall candidate lists (FluidWalls::findHits) against the
// plane they stand for: a water column on a floor meshed as 2 triangles and as 18,432
// (each particle near it then has ~1,000 triangles in reach, far beyond the lists' first
// capacity: the overflow fallback to the bins and the doubling of the lists run) must move
// the same, up to the round-off of closest points on different triangles of one plane.
#include <catch2/catch.hpp>
#include <iostream>

#include "DemTestSupport.hpp"
#include "SphCaseSupport.hpp"

using namespace sabo;
using solver::Vec3;

namespace {
solver::Particles columnOnFloor(int divisions, int steps) {
    const double L0 = 0.025, side = 0.2;
    solver::Solver s(test::DamBreak3D::config(L0, false, 0.1), {test::DamBreak2D::water(10.0 * std::sqrt(2.0 * 9.81 * side))});
    solver::fillBox(s.particles(), {0, 0, 0}, {side, side, side}, L0, 3, 0, s.materials()[0]);
    solver::setHydrostatic(s.particles(), 0, s.particles().size(), s.materials()[0], 9.81, Vec3::UnitZ(), side);
    s.addWalls(test::planeSurface(Vec3(0.1, 0.1, 0.0), Vec3::UnitX(), Vec3::UnitY(), 0.3, divisions, "floor"), "floor");
    s.initialize();
    for (int k = 0; k < steps; ++k) s.step();
    return s.particles();
}
}  // namespace

TEST_CASE("wall candidate lists: a finely meshed floor acts as the same plane as a coarse one", "[sph][walls]") {
    const int steps = 40;
    const solver::Particles coarse = columnOnFloor(1, steps), fine = columnOnFloor(96, steps);
    REQUIRE(coarse.size() == fine.size());
    double dx = 0, dv = 0, vmax = 0, zmin = 1;
    for (std::size_t i = 0; i < coarse.size(); ++i) {
        REQUIRE(coarse.id[i] == fine.id[i]);
        dx = std::max(dx, (coarse.x[i] - fine.x[i]).norm());
        dv = std::max(dv, (coarse.v[i] - fine.v[i]).norm());
        vmax = std::max(vmax, coarse.v[i].norm());
        zmin = std::min(zmin, fine.x[i].z());
    }
    std::cout << "wall candidates (column of " << coarse.size() << " on a floor of 2 vs 18432 triangles, " << steps
              << " steps): max |dx| " << dx << " m, max |dv| " << dv << " m/s (max speed " << vmax << " m/s)\n";
    CHECK(dx < 1e-10);
    CHECK(dv < 1e-8);
    CHECK(vmax > 1e-3);  // the column moved (it settles onto the floor)
    CHECK(zmin > 0.0);   // no particle crossed the floor
}
