// Conservation and determinism of the SPH solver on dam breaks (walls active):
// total mass is exact; the momentum change equals the impulse of gravity plus the walls
// (Solver accumulates the wall impulse in its kicks); no particle crosses a wall; and a
// run is bit-identical when repeated with the same thread count and between 1 and 2
// threads (every pass is gather-style, see Solver.hpp).
#include <catch2/catch.hpp>
#include <iostream>
#include <omp.h>

#include "SphCaseSupport.hpp"

using namespace sabo;
using solver::Vec3;

TEST_CASE("SPH dam break conserves mass, balances momentum with gravity and walls, keeps particles inside",
          "[sph][conservation]") {
    const double a = 0.1, length = 3.0 * a;
    test::DamBreak2D d(a, 2.0, length, 16, 10.0, true, 0.1);
    const auto& P = d.solver.particles();
    const double mass0 = test::totalMass(P);
    const Vec3 p0 = test::totalMomentum(P);
    bool escaped = false;
    double maxResidual = 0, maxWallImpulse = 0;
    while (d.solver.time() * d.timeScale() < 4.0) {  // the surge hits the far wall at T ~ 2.5
        d.solver.step();
        for (const Vec3& x : P.x) escaped |= x.x() < 0 || x.x() > length || x.z() < 0;
        const Vec3 impulse = mass0 * d.solver.config().gravity * d.solver.time() + d.solver.state().wallImpulse;
        maxResidual = std::max(maxResidual, (test::totalMomentum(P) - p0 - impulse).norm());
        maxWallImpulse = std::max(maxWallImpulse, d.solver.state().wallImpulse.norm());
    }
    const double weightImpulse = mass0 * 9.81 * d.solver.time();
    std::cout << "conservation (2D dam break, " << P.size() << " particles, " << d.solver.stepCount()
              << " steps): max |dp - impulse| = " << maxResidual << " N s/m, wall impulse " << maxWallImpulse
              << ", weight impulse " << weightImpulse << "\n";
    CHECK(test::totalMass(P) == mass0);
    CHECK(maxWallImpulse > 0.5 * weightImpulse);  // the walls did carry the column
    CHECK(maxResidual < 1e-10 * weightImpulse);
    CHECK_FALSE(escaped);
}

namespace {
// 3D dam break with 4,096 particles (above the solver's serial threshold), 60 steps.
struct Run3D {
    solver::Particles particles;
    std::vector<Vec3> partForces;  // N, on each wall part after the last step
};
Run3D run3D(int threads) {
    const int saved = omp_get_max_threads();
    omp_set_num_threads(threads);
    test::DamBreak3D d(0.1, 2.0, 0.3, 0.05, 16, 10.0, true, 0.1);
    for (int k = 0; k < 60; ++k) d.solver.step();
    omp_set_num_threads(saved);
    return {d.solver.particles(), d.solver.partForces()};
}
bool bitIdentical(const solver::Particles& p, const solver::Particles& q) {
    if (p.size() != q.size()) return false;
    for (std::size_t i = 0; i < p.size(); ++i)
        if (p.id[i] != q.id[i] || p.x[i] != q.x[i] || p.v[i] != q.v[i] || p.rho[i] != q.rho[i] || p.a[i] != q.a[i])
            return false;
    return true;
}
}  // namespace

TEST_CASE("SPH runs are bit-identical for the same thread count and between 1 and 2 threads", "[sph][determinism]") {
    const Run3D runA = run3D(2), runB = run3D(2), runOne = run3D(1);
    const solver::Particles &twoA = runA.particles, &twoB = runB.particles, &one = runOne.particles;
    REQUIRE(twoA.size() == 4096);
    CHECK(bitIdentical(twoA, twoB));
    CHECK(bitIdentical(twoA, one));
    // The forces on the walls too (probes.csv), not only the particles.
    CHECK(runA.partForces == runOne.partForces);
    double floorForce = 0;
    for (const Vec3& f : runOne.partForces) floorForce = std::max(floorForce, f.norm());
    CHECK(floorForce > 0);
    // The run moved: the test compares states that differ from the initial lattice.
    double vmax = 0;
    for (const Vec3& v : one.v) vmax = std::max(vmax, v.norm());
    std::cout << "determinism (3D dam break, 4096 particles, 60 steps): max speed " << vmax << " m/s\n";
    CHECK(vmax > 0.01);
}
