// V3 (docs/validation.md): angle of repose of a poured heap. Grains (d = 2 cm +-10 %) are poured
// in small batches onto a rough floor and build a cone; once at rest the cone's flank is
// fitted. The angle is reported, and asserted only to lie in the physically sensible range
// for these frictions: with mu_s = 0.5-1 and mu_r = 0.1, DEM heaps of near-monosized
// spheres stand at roughly 20-35 degrees (Zhou, Wright, Yang, Xu & Yu 1999, Physica A 269;
// Zhou et al. 2002, Powder Technology 125, figures 4-5). We accept 15-45 (50 for mu_s = 1)
// degrees: a heap of 432 grains is only about five grains high, so its flank is rough.
#include <catch2/catch.hpp>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <iostream>
#include <map>
#include <numbers>

#include "DemTestSupport.hpp"
#include "solver/dem/GrainFill.hpp"

using namespace sabo::solver;
using namespace sabo::solver::dem;

namespace {

struct Heap {
    double angleDeg, height, kineticEnergy, time;
    bool atRest;
    std::size_t grains;
};

// Grains are poured onto the floor in small batches (a 3 x 3 layer every 60 ms, dropped
// from just above the heap's current top), like sand from a funnel, so the heap grows at
// its angle of repose instead of spreading from one high impact.
Heap pourHeap(double mu, double muR, int batches) {
    DemParams p;
    p.normk = -5.0e3;  // direct K_n (N/m): ~1 % overlap under the heap's weight, cheap steps
    p.ndamp = 0.7;
    p.tdamp = 0.4;
    p.friction = mu;
    p.rolling_friction = muR;
    p.wall.stiffness = 5.0e3;
    p.wall.damping = 0.7;
    p.wall.friction = 1.0;  // paper's DEM-terrain friction
    p.wall.rolling_friction = muR;
    DemStepper dem(p, {GrainMaterial{}});
    const double rMin = 0.009, rMax = 0.011, spacing = 0.025, clearance = 0.02;
    Grains& G = dem.grains();
    // Drops a batch just above the landed grains; waits (returns false) while grains of
    // an earlier batch are still falling through that space.
    auto pour = [&](int batch) {
        double top = 0.0;
        for (std::size_t i = 0; i < G.size(); ++i)
            if (G.contacts[i] + G.wallContacts[i] > 0) top = std::max(top, G.x[i].z() + G.radius[i]);
        const double z0 = top + clearance;
        for (std::size_t i = 0; i < G.size(); ++i)
            if (G.x[i].z() + G.radius[i] > z0 - rMax && G.x[i].z() - G.radius[i] < z0 + spacing + rMax) return false;
        fillLattice(G, {.lo = Vec3(-1.5 * spacing, -1.5 * spacing, z0), .hi = Vec3(1.6 * spacing, 1.6 * spacing, z0 + 1.1 * spacing),
                        .spacing = spacing, .radiusMin = rMin, .radiusMax = rMax, .density = 2650.0,
                        .jitter = 0.001, .seed = std::uint64_t(batch + 1)});
        return true;
    };
    pour(0);
    // The first batch sets the largest radius the walls are binned for.
    G.radius[0] = rMax;
    G.m[0] = 2650.0 * 4.0 / 3.0 * std::numbers::pi * rMax * rMax * rMax;
    G.inertia[0] = 0.4 * G.m[0] * rMax * rMax;
    dem.addWalls(sabo::test::floorSurface(0.5, 10));
    dem.initialize();
    const double interval = 0.06;  // a 2 cm drop takes 64 ms
    for (int b = 1; b < batches;) {
        dem.advance(interval);
        if (pour(b)) {
            dem.admitNewGrains();
            ++b;
        }
    }
    double mass = 0.0;
    for (double m : G.m) mass += m;
    double ke = 0.0;
    const double tEnd = dem.time() + 2.0;
    bool rest = false;
    while (dem.time() < tEnd && !rest) {
        dem.advance(0.01);
        ke = sabo::test::kineticEnergy(G);
        rest = ke < 0.5 * mass * 4e-6;  // rms speed below 2 mm/s
    }
    // Flank profile: top of the heap (max z + R) in radial bins of one diameter around the
    // axis of the heap body (grains with three or more contacts; a few grains roll far out).
    Vec3 axis = Vec3::Zero();
    int body = 0;
    for (std::size_t i = 0; i < G.size(); ++i)
        if (G.contacts[i] + G.wallContacts[i] >= 3) axis += G.x[i], ++body;
    REQUIRE(body > 0);
    axis /= double(body);
    const double bin = 2.0 * rMax;
    std::map<int, double> top;
    for (std::size_t i = 0; i < G.size(); ++i) {
        const double r = std::hypot(G.x[i].x() - axis.x(), G.x[i].y() - axis.y());
        double& t = top[int(r / bin)];
        t = std::max(t, G.x[i].z() + G.radius[i]);
    }
    int peakBin = 0;
    double peak = 0.0;
    for (auto [k, z] : top)
        if (z > peak) peak = z, peakBin = k;
    // Least-squares line through the bins outside the peak whose top lies between 15 % and
    // 85 % of the way from one grain layer (2 R) to the peak: no summit, no toe.
    const double base = 2.0 * rMax, lo = base + 0.15 * (peak - base), hi = base + 0.85 * (peak - base);
    double sr = 0, sz = 0, srr = 0, srz = 0;
    int n = 0;
    for (auto [k, z] : top) {
        if (k <= peakBin || z < lo || z > hi) continue;
        const double r = (k + 0.5) * bin;
        sr += r, sz += z, srr += r * r, srz += r * z, ++n;
    }
    REQUIRE(n >= 3);
    const double slope = (n * srz - sr * sz) / (n * srr - sr * sr);
    return {std::atan(-slope) * 180.0 / std::numbers::pi, peak, ke, dem.time(), rest, G.size()};
}

void reportAndCheck(double mu, double muR, double maxDeg) {
    const auto t0 = std::chrono::steady_clock::now();
    const Heap heap = pourHeap(mu, muR, 48);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    std::cout << "V3 angle of repose (" << heap.grains << " grains, mu_s " << mu << ", mu_r " << muR
              << ", floor mu 1): " << heap.angleDeg << " deg, heap height " << 1000 * heap.height
              << " mm, at rest after " << heap.time << " s simulated (kinetic energy " << heap.kineticEnergy << " J), "
              << seconds << " s wall\n";
    CHECK(heap.atRest);
    CHECK(heap.angleDeg > 15.0);
    CHECK(heap.angleDeg < maxDeg);
}

}  // namespace

TEST_CASE("a poured heap (mu_s 0.5, mu_r 0.1) stands at a sensible angle of repose", "[dem][V3]") {
    reportAndCheck(0.5, 0.1, 45.0);
}

TEST_CASE("a poured heap (mu_s 1, mu_r 0.1, docs/validation.md V3) stands at a sensible angle of repose", "[dem][V3]") {
    // Friction beyond ~0.6 hardly steepens a heap any more (Zhou et al. 2002, figure 4).
    reportAndCheck(1.0, 0.1, 50.0);
}
