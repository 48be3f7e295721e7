// The DEM's per-grain wall candidate lists (DemStepper::buildWallCandidates) against the
// plane they stand for: grains dropped with a sideways velocity onto a floor meshed as 2
// triangles and as 18,432 (each grain then has ~50 triangles in reach, beyond the lists'
// first capacity of 16: the lists grow and are redone) bounce and roll the same, up to the
// round-off of closest points on different triangles of one plane; and a run resumed from
// its state (the lists made afresh) continues bit-identically.
#include <catch2/catch.hpp>
#include <iostream>

#include "DemTestSupport.hpp"

using namespace sabo::solver;
using namespace sabo::solver::dem;

namespace {

DemStepper droppedGrains(int divisions) {
    DemParams p;
    p.normk = -2.0e3;
    p.wall.stiffness = 2.0e3;
    p.wall.friction = 0.5;
    DemStepper dem(p, {GrainMaterial{}});
    for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j)  // 2.5 cm apart: they never touch each other
            dem.grains().add(Vec3(-0.04 + 0.025 * i, -0.04 + 0.025 * j, 0.006 + 0.001 * i),
                             Vec3(0.3 + 0.05 * j, 0.1 * i - 0.15, 0.0), 0.005, 2650.0, 0);
    dem.addWalls(sabo::test::floorSurface(0.1, divisions), "floor");
    dem.initialize();
    return dem;
}

}  // namespace

TEST_CASE("DEM wall candidate lists: a finely meshed floor acts as the same plane as a coarse one", "[dem][walls]") {
    DemStepper coarse = droppedGrains(1), fine = droppedGrains(96);
    const double dt = 1e-3;
    double dx = 0.0, travel = 0.0;
    int contacts = 0;
    for (int s = 0; s < 100; ++s) {
        coarse.advance(dt);
        fine.advance(dt);
        for (std::size_t i = 0; i < coarse.grains().size(); ++i) contacts += fine.grains().wallContacts[i];
    }
    for (std::size_t i = 0; i < coarse.grains().size(); ++i) {
        dx = std::max(dx, (coarse.grains().x[i] - fine.grains().x[i]).norm());
        travel = std::max(travel, std::abs(fine.grains().x[i].x() + 0.04 - 0.025 * double(i / 4)));
    }
    std::cout << "DEM wall candidates (16 grains on a floor of 2 vs 18432 triangles, 0.1 s): max |dx| " << dx
              << " m, grains travelled up to " << travel << " m, " << contacts << " grain-wall contact-steps\n";
    CHECK(contacts > 500);   // the grains rest on and roll over the floor most of the time
    CHECK(travel > 0.02);    // each crossed several of the fine floor's 2 mm triangles
    CHECK(dx < 1e-10);
}

TEST_CASE("DEM wall candidate lists: a resumed run continues bit-identically", "[dem][walls]") {
    DemStepper a = droppedGrains(96), b = droppedGrains(96);
    for (int s = 0; s < 30; ++s) a.advance(1e-3);
    // b takes a's grains and state, as a checkpoint restores them.
    b.grains() = a.grains();
    b.resume(a.state());
    for (int s = 0; s < 30; ++s) {
        a.advance(1e-3);
        b.advance(1e-3);
    }
    bool same = true;
    for (std::size_t i = 0; i < a.grains().size(); ++i)
        same = same && a.grains().x[i] == b.grains().x[i] && a.grains().v[i] == b.grains().v[i];
    CHECK(same);
}
