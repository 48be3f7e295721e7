// V1 (docs/validation.md): a 2D water column H = 1 m at rest in a box. After settling the
// pressure at depth z is rho g z within 2% below the top two layers; the free surface stays
// within L0/2 of H; kinetic energy decays; momentum change equals the impulse of gravity
// and walls; no particle leaves the box.
#include <catch2/catch.hpp>
#include <iostream>
#include <map>

#include "SphCaseSupport.hpp"

using namespace sabo;
using namespace sabo::solver;

TEST_CASE("V1 hydrostatic column: pressure within 2% of rho g z", "[validation][V1]") {
    const double H = 1.0, W = 0.5, L0 = H / 40.0, g = 9.81;
    SolverConfig cfg;
    cfg.dim = 2;
    cfg.particle_spacing = L0;
    cfg.h_over_L0 = 1.3;
    cfg.av_alpha = 0.05;
    MaterialParams water;
    water.c0 = 10.0 * std::sqrt(2.0 * g * H);
    Solver s(cfg, {water});
    fillBox(s.particles(), {0, 0, 0}, {W, 0, H}, L0, 2, 0, water);
    setHydrostatic(s.particles(), 0, s.particles().size(), water, g, Vec3::UnitZ(), H);
    s.addWalls(openBox({0, -L0, 0}, {W, L0, 2 * H}, 2), "box");
    s.initialize();

    const Vec3 p0 = test::totalMomentum(s.particles());
    const double mass0 = test::totalMass(s.particles());
    // Kinetic energy averaged over the first and the last third of the run: the acoustic
    // ringing of the start must decay (a single sample would catch a random phase).
    double keFirst = 0, keLast = 0, t = 0;
    int nFirst = 0, nLast = 0;
    bool escaped = false;
    const double tEnd = 1.5;
    while (s.time() < tEnd) {
        s.step();
        const double ke = test::kineticEnergy(s.particles());
        if (s.time() < tEnd / 3) keFirst += ke, ++nFirst;
        if (s.time() > 2 * tEnd / 3) keLast += ke, ++nLast;
        for (const Vec3& x : s.particles().x) escaped |= x.x() < 0 || x.x() > W || x.z() < 0;
    }
    keFirst /= nFirst;
    keLast /= nLast;
    t = s.time();
    const Particles& P = s.particles();

    // Layer means of pressure against rho0 g depth (depth from the initial surface H).
    std::map<long, std::pair<double, int>> layers;
    double zTop = 0;
    for (std::size_t i = 0; i < P.size(); ++i) {
        const long k = std::lround(P.x[i].z() / L0 - 0.5);
        layers[k].first += P.p[i];
        layers[k].second += 1;
        zTop = std::max(zTop, P.x[i].z());
    }
    double worst = 0;
    for (const auto& [k, sum] : layers) {
        const double depth = H - (k + 0.5) * L0;
        if (depth < 2.0 * L0) continue;  // top two layers excluded (docs/validation.md)
        const double pm = sum.first / sum.second, pe = water.rho0 * g * depth;
        worst = std::max(worst, std::abs(pm - pe) / pe);
    }
    const double surface = zTop + 0.5 * L0;
    const Vec3 impulse = mass0 * cfg.gravity * t + s.state().wallImpulse;
    const Vec3 dp = test::totalMomentum(P) - p0;
    std::cout << "V1 hydrostatic (2D, " << P.size() << " particles, L0 = " << L0 << " m, " << s.stepCount()
              << " steps): max layer pressure error " << 100 * worst << " %, free surface " << surface
              << " m (H = " << H << "), mean KE first/last third " << keFirst << " / " << keLast << " J/m, momentum residual "
              << (dp - impulse).norm() << " N s/m of weight impulse " << mass0 * g * t << "\n";
    CHECK(worst < 0.02);
    CHECK(std::abs(surface - H) < 0.5 * L0);
    CHECK(keLast < keFirst);
    CHECK(keLast < 1e-6 * mass0 * g * H);  // no spurious jets: ~0.1 mm/s rms
    CHECK(test::totalMass(P) == mass0);
    CHECK((dp - impulse).norm() < 1e-9 * mass0 * g * t);
    CHECK_FALSE(escaped);
}
