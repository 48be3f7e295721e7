// What diverged the free-slip Yohutagawa run after its front hit the check dam
// (data/yohutagawa/sensitivity/README.md, fs40gL, t = 64.9 and 66.2 s), in small set-ups.
// Particles splashed over the dam flew on alone, and their continuity density fell through
// 0 (0.13, then -1.3 kg/m^3; DensityFloor.hpp explains why). Three places still read it:
//  1. the CFL limit's MEPH shear-wave speed sqrt(4 G / 3 rho), which cut the step from
//     1.2e-3 to 6e-5 s; it must use the pair density (a thinned particle is still slurry
//     at rho_cut, the gap around it is air);
//  2. (the amplifier) the soft-constraint wall stiffness SOFSCL m / dt^2 of every resting
//     bed contact, which the step cut raised 360-fold at unchanged penetration: the bed
//     particles were launched (139 m/s within 4 ms) and the grains of the pile after them.
//     The grains' wall stiffness on the DEM sub-step (which follows the SPH step down) now
//     follows a step cut slowly (SoftConstraintStep.hpp). The SPH walls keep dt (V5 needs
//     them to stiffen with the step), which item 1 keeps from being cut by a lone particle;
//  3. the grains' Shepard sums S_k = sum m_a/rho_a W: a grain flying over the dam with a
//     thinned particle summed S_k = -0.02 and got 1/S_k forces (FluidAtGrains.hpp).
// Later (t = 82-84 s) the flow left the DEM over its south edge, and particles beyond the
// terrain's open rim, below its plane, counted as penetrated by their distance from the
// rim: the penalty threw them back at 280-510 m/s (RigidSurface.hpp).
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <iostream>

#include "DemTestSupport.hpp"
#include "SphCaseSupport.hpp"
#include "solver/CoupledSolver.hpp"
#include "solver/dem/GrainFill.hpp"

using namespace sabo;
using namespace sabo::solver;

namespace {
// A soft MEPH slurry (Table 4's density and yield stress; G and c0 small so steps are long).
MaterialParams slurry() {
    MaterialParams m;
    m.model = MaterialModel::ElasticPlasticHydro;
    m.rho0 = 1650.0;
    m.c0 = 20.0;
    m.mu = 0.11;
    m.shear_modulus = 2.0e5;
    m.yield_stress = 4.0e4;
    return m;
}

SolverConfig config3d(double L0) {
    SolverConfig c;
    c.dim = 3;
    c.particle_spacing = L0;
    c.h_over_L0 = 1.25;
    c.density_floor = true;  // as the Yohutagawa case (simulate.density_floor)
    return c;
}

constexpr double L0 = 0.2;

// Slurry filling [0, W]^2 x [0, H] at hydrostatic density.
void fillSlurry(Solver& s, double W, double H) {
    fillBox(s.particles(), {0, 0, 0}, {W, W, H}, L0, 3, 0, slurry());
    setHydrostatic(s.particles(), 0, s.particles().size(), slurry(), 9.81, Vec3::UnitZ(), H);
}

// The same in an open box W x W x 2 W (free slip); the caller adds what else it needs,
// then initializes.
Solver slurryInBox(double W, double H) {
    Solver s(config3d(L0), {slurry()});
    fillSlurry(s, W, H);
    s.addWalls(openBox({0, 0, 0}, {W, W, 2 * W}, 3), "box");
    return s;
}

}  // namespace

TEST_CASE("a thinned lone MEPH particle does not cut the step (CFL at the pair density)", "[sph][splash]") {
    // The same slab, once with a far particle at rho0 and once with it thinned to 1e-4 rho0:
    // the first step must be the same (the lone particle's stress is 0 either way).
    auto firstStep = [](double rhoLone) {
        Solver s = slurryInBox(1.2, 0.6);
        fillBox(s.particles(), {5.0, 5.0, 5.0}, {5.2, 5.2, 5.2}, L0, 3, 0, slurry());  // one particle, 5 m off
        s.particles().rho.back() = rhoLone;
        s.initialize();
        return s.step().dt;
    };
    const double reference = firstStep(slurry().rho0), thinned = firstStep(1e-4 * slurry().rho0);
    std::cout << "splash: first step " << reference << " s, with a particle at 1e-4 rho0 " << thinned << " s\n";
    CHECK(thinned == Approx(reference).epsilon(1e-12));
}

TEST_CASE("a step cut leaves a grain resting on the floor at rest (soft-constraint sub-step)", "[dem][splash]") {
    dem::DemParams p;
    p.wall.penalty_alpha = 0.0;  // the soft constraint alone holds the grain
    dem::DemStepper d(p, {dem::GrainMaterial{}});
    const double r = 0.5;
    d.grains().add(Vec3(0, 0, r), Vec3::Zero(), r, 2650.0, 0);
    d.addWalls(test::floorSurface(2.0, 2));
    d.initialize();
    const double dt = 1e-3;  // shorter than the grain's critical step: one sub-step each
    for (int k = 0; k < 2000; ++k) d.advance(dt);
    const double weight = d.grains().m[0] * 9.81, vSettled = d.grains().v[0].norm();
    double vMax = 0.0, fMax = 0.0;
    for (int k = 0; k < 400; ++k) {
        d.advance(dt / 20.0);
        vMax = std::max(vMax, d.grains().v[0].norm());
        fMax = std::max(fMax, -d.partForces()[0].z());
    }
    std::cout << "splash: grain settled at " << vSettled << " m/s; after the cut: max speed " << vMax
              << " m/s, largest floor force " << fMax / weight << " x weight\n";
    // Released at once, the 400-fold stiffness gave 0.05 m/s and 44 x the weight; relaxing
    // over dt_c's decay (SoftConstraintStep.hpp) leaves mm/s and a fraction of the weight.
    CHECK(vMax < 0.01);
    CHECK(fMax < 1.5 * weight);
}

TEST_CASE("a grain's coupling forces do not depend on a thinned neighbour's continuity density", "[coupled][splash]") {
    // Slurry around two grains; the fluid particle nearest to the first grain is thinned
    // below its floor (rho_cut = rho0) to 0.5 rho0 in one run and through 0 to -0.02 rho0
    // in the other. Below the floor every force sees rho_cut either way (DensityFloor.hpp),
    // so both runs must step alike: same grain forces, same particle motion.
    auto run = [](double thinned) {
        Solver sph(config3d(L0), {slurry()});
        fillSlurry(sph, 1.2, 0.8);
        dem::DemStepper d(dem::DemParams{}, {dem::GrainMaterial{}});
        d.grains().add(Vec3(0.45, 0.6, 0.4), Vec3::Zero(), 0.1, 2650.0, 0);
        d.grains().add(Vec3(0.8, 0.6, 0.4), Vec3::Zero(), 0.1, 2650.0, 0);
        auto s = std::make_unique<CoupledSolver>(std::move(sph), std::move(d), CouplingParams{});
        s->addWalls(openBox({0, 0, 0}, {1.2, 1.2, 2.4}, 3), "box");  // to the grains and the fluid
        s->initialize();
        Particles& P = s->sph().particles();
        std::size_t nearest = 0;
        for (std::size_t i = 0; i < P.size(); ++i)
            if ((P.x[i] - s->dem().grains().x[0]).norm() < (P.x[nearest] - s->dem().grains().x[0]).norm()) nearest = i;
        P.rho[nearest] = thinned * slurry().rho0;
        for (int k = 0; k < 5; ++k) s->step();
        return std::make_pair(s->dem().grains().fExt, P.v);
    };
    const auto [forceA, vA] = run(0.5);
    const auto [forceB, vB] = run(-0.02);
    double worst = 0.0, scale = 0.0;
    for (std::size_t k = 0; k < forceA.size(); ++k) {
        worst = std::max(worst, (forceA[k] - forceB[k]).norm());
        scale = std::max(scale, forceA[k].norm());
    }
    double dv = 0.0;
    for (std::size_t i = 0; i < vA.size(); ++i) dv = std::max(dv, (vA[i] - vB[i]).norm());
    std::cout << "splash: grain coupling force " << scale << " N, difference " << worst
              << " N; largest particle velocity difference " << dv << " m/s\n";
    CHECK(worst <= 1e-9 * scale);
    CHECK(dv <= 1e-9);
}

TEST_CASE("a particle beyond the terrain's edge (the model's open rim) is not behind it", "[surface][splash]") {
    // A 4 m x 4 m floor at z = 0 (rim at |x|, |y| = 2), and points 1 m beyond its edge, a
    // corner and 0.5 m under it: the closest feature is the rim, the distance positive.
    TriangleSurface terrain = test::floorSurface(2.0, 4, "terrain");
    terrain.rimIsModelEdge = true;
    const RigidSurface floor(terrain, 4.0);
    for (const Vec3& p : {Vec3(0.3, -3.0, -0.5), Vec3(3.0, 0.7, -0.5), Vec3(2.7, 2.7, -0.5)}) {
        SurfaceHit hit;
        floor.forEachPartHit(p, 4.0, [&](const SurfaceHit& h) { hit = h; });
        INFO("point " << p.transpose() << ": distance " << hit.distance << ", normal " << hit.normal.transpose());
        CHECK(hit.triangle >= 0);
        CHECK(hit.distance > 0.0);
        CHECK(hit.normal.z() < 0.0);  // from the rim towards the point, which lies below it
    }
    // Under the floor, inside its rim: still behind (penetrated) as before; and a container
    // floor (the rim not the model's edge) keeps the pseudo-normal test beyond its rim.
    SurfaceHit under, container;
    floor.forEachPartHit(Vec3(0.3, -1.0, -0.5), 4.0, [&](const SurfaceHit& h) { under = h; });
    CHECK(under.distance == Approx(-0.5));
    CHECK(under.normal.z() == Approx(1.0));
    RigidSurface(test::floorSurface(2.0, 4), 4.0).forEachPartHit(Vec3(0.3, -3.0, -0.5), 4.0, [&](const SurfaceHit& h) {
        container = h;
    });
    CHECK(container.distance < 0.0);

    // In a run: a particle that has left the floor over its rim falls freely (no wall force).
    Solver s(config3d(L0), {slurry()});
    // 0.36 m (< 2h) beyond the rim y = -2 and below the floor's plane: centre (0.1, -2.3, -0.2).
    fillBox(s.particles(), {0.0, -2.4, -0.3}, {0.2, -2.2, -0.1}, L0, 3, 0, slurry());
    s.addWalls(terrain, "terrain");
    s.initialize();
    for (int k = 0; k < 20; ++k) s.step();
    const Vec3 v = s.particles().v[0];
    std::cout << "splash: particle beyond the rim after " << s.time() << " s: v = " << v.transpose() << " m/s\n";
    CHECK(std::abs(v.y()) < 1e-9);
    CHECK(v.z() == Approx(-9.81 * s.time()).epsilon(1e-9));
}
