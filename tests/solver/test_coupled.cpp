// The coupled SPH-DEM-FEM step (CoupledSolver): momentum bookkeeping of the coupling to
// round-off, bit-identical results for 1 and 2 threads, a checkpoint round trip that
// continues bit-identically, and a settled grain bed whose floor force is its buoyant weight.
#include <catch2/catch.hpp>
#include <algorithm>
#include <cmath>
#include <iostream>
#include <omp.h>

#include "TestSupport.hpp"
#include "solver/CoupledSolver.hpp"
#include "solver/core/HydrostaticStart.hpp"
#include "solver/core/ParticleFill.hpp"
#include "solver/dem/GrainFill.hpp"
#include "solver/io/Checkpoint.hpp"
#include "solver/io/GrainFields.hpp"
#include "solver/io/GrainSnapshot.hpp"

using namespace sabo::solver;

namespace {

constexpr double g = 9.81;

// A water tank of side `side` and depth `depth` (L0 spacing) with a block of grains of
// radius r (lattice spacing 2.2 r) in [grainLo, grainHi].
std::unique_ptr<CoupledSolver> tank(double side, double depth, double L0, double r, const Vec3& grainLo,
                                    const Vec3& grainHi, double dtMax = 0.0, double grow = 1.0,
                                    CouplingModel model = CouplingModel::DragBuoyancy, int refreshSteps = 1) {
    SolverConfig c;
    c.dim = 3;
    c.particle_spacing = L0;
    c.h_over_L0 = 1.3;
    c.av_alpha = 0.05;
    if (dtMax > 0) c.dt_max = dtMax;
    MaterialParams water;
    water.c0 = 10.0 * std::sqrt(2.0 * g * depth) + 5.0;
    Solver sph(c, {water});
    fillBox(sph.particles(), {0, 0, 0}, {side, side, depth}, L0, 3, 0, water);
    setHydrostatic(sph.particles(), 0, sph.particles().size(), water, g, Vec3::UnitZ(), depth);
    dem::DemParams dp;
    dp.normk = -1e3;  // the paper's lab stiffness, N/m
    dp.wall.stiffness = 1e3;
    dem::GrainMaterial glass;
    glass.density = 2500.0;
    dem::DemStepper dem(dp, {glass});
    dem::fillLattice(dem.grains(), {grainLo, grainHi, 2.2 * r, r, r, 2500.0, 0, 0.0, 1});
    dem::Grains& G = dem.grains();
    for (std::size_t k = 0; k < G.size(); ++k) {  // grow > 1.1: neighbours overlap, contacts from the start
        G.radius[k] *= grow;
        G.m[k] = glass.density * dem::sphereVolume(G.radius[k]);
        G.inertia[k] = 0.4 * G.m[k] * G.radius[k] * G.radius[k];
    }
    CouplingParams cp;
    cp.model = model;
    cp.refresh_steps = refreshSteps;
    auto run = std::make_unique<CoupledSolver>(std::move(sph), std::move(dem), cp);
    run->addWalls(openBox({0, 0, 0}, {side, side, 2.0 * depth}, 3), "tank");
    return run;
}

Vec3 momentum(const CoupledSolver& s) {
    Vec3 p = Vec3::Zero();
    const auto& P = s.sph().particles();
    for (std::size_t i = 0; i < P.size(); ++i) p += P.m[i] * P.v[i];
    const auto& G = s.dem().grains();
    for (std::size_t k = 0; k < G.size(); ++k) p += G.m[k] * G.v[k];
    return p;
}
double mass(const CoupledSolver& s) {
    double m = 0;
    for (double x : s.sph().particles().m) m += x;
    for (double x : s.dem().grains().m) m += x;
    return m;
}
Vec3 sum(const std::vector<Vec3>& v) {
    Vec3 s = Vec3::Zero();
    for (const Vec3& x : v) s += x;
    return s;
}

}  // namespace

TEST_CASE("coupled step: momentum of fluid + grains changes by gravity, wall and the half-step coupling lag only",
          "[coupled]") {
    // Grains suspended mid-tank (they touch no wall in 40 steps); dt held constant by dt_max.
    const double dt = 2e-5;
    const auto model = GENERATE(CouplingModel::DragBuoyancy, CouplingModel::LocallyAveraged);
    // Held coupling (refresh_steps 8): the fluid gets minus the held forces at every step.
    const int refreshSteps = GENERATE(1, 8);
    auto run = tank(0.04, 0.04, 0.004, 0.002, {0.012, 0.012, 0.014}, {0.028, 0.028, 0.03}, dt, 1.0, model,
                    refreshSteps);
    run->initialize();
    const Vec3 p0 = momentum(*run), F0 = sum(run->dem().grains().fExt);
    REQUIRE(run->dem().grains().size() == 27);
    REQUIRE(F0.norm() > 0.0);
    const int steps = 40;
    for (int n = 0; n < steps; ++n) REQUIRE(run->step().dt == dt);
    for (const Vec3& f : run->debrisPartForces()) REQUIRE(f.norm() == 0.0);  // no grain reached a wall
    const Vec3 FN = sum(run->dem().grains().fExt);
    // Fluid: -(F0/2 + F1 + ... + F_{N-1} + FN/2) dt; grains: (F0 + ... + F_{N-1}) dt.
    const Vec3 expected = mass(*run) * Vec3(0, 0, -g) * (steps * dt) + run->sph().state().wallImpulse + 0.5 * dt * (F0 - FN);
    const Vec3 change = momentum(*run) - p0;
    const double scale = mass(*run) * g * steps * dt;
    INFO("momentum change " << change.transpose() << " expected " << expected.transpose());
    std::cout << "coupled momentum (model " << int(model) << ", refresh_steps " << refreshSteps << "): residual "
              << (change - expected).norm() / scale << " of the gravity impulse; coupling force on the grains "
              << FN.norm() << " N; " << run->couplingRefreshes() << " evaluations in " << steps << " steps\n";
    CHECK((change - expected).norm() < 1e-12 * scale);
    if (refreshSteps > 1) CHECK(run->couplingRefreshes() <= 1 + steps / refreshSteps);
    else CHECK(run->couplingRefreshes() == 1 + steps);
}

TEST_CASE("coupled step: bit-identical for 1 and 2 threads", "[coupled][determinism]") {
    // 600 grains: above the DEM's parallel threshold (512), so both code paths run.
    const auto model = GENERATE(CouplingModel::DragBuoyancy, CouplingModel::LocallyAveraged);
    auto runWith = [&](int threads) {
        omp_set_num_threads(threads);
        auto run = tank(0.06, 0.04, 0.004, 0.002, {0.004, 0.004, 0.002}, {0.056, 0.056, 0.03}, 0.0, 1.0, model);
        run->initialize();
        for (int n = 0; n < 30; ++n) run->step();
        return run;
    };
    const int before = omp_get_max_threads();
    auto a = runWith(1), b = runWith(2);
    omp_set_num_threads(before);
    REQUIRE(a->dem().grains().size() >= 512);
    CHECK(a->time() == b->time());
    CHECK(a->dem().grains().x == b->dem().grains().x);
    CHECK(a->dem().grains().w == b->dem().grains().w);
    CHECK(a->sph().particles().x == b->sph().particles().x);
    CHECK(a->sph().particles().v == b->sph().particles().v);
    CHECK(a->sph().particles().eps == b->sph().particles().eps);
    CHECK(a->debrisPartForces() == b->debrisPartForces());
}

TEST_CASE("coupled checkpoint: grains, contact springs and Verlet lists restored - the run continues bit-identically",
          "[coupled][io]") {
    sabo::test::ScratchDir dir("coupled_checkpoint");
    const auto file = dir.path() / "checkpoint.h5";
    const auto model = GENERATE(CouplingModel::DragBuoyancy, CouplingModel::LocallyAveraged);
    // Held coupling (refresh_steps 8): the run that wrote the checkpoint evaluates afresh at
    // the next step, as the resumed one does.
    const int refreshSteps = GENERATE(1, 8);
    auto make = [&] {
        return tank(0.04, 0.03, 0.004, 0.002, {0.004, 0.004, 0.0}, {0.036, 0.036, 0.012}, 0.0, 1.3, model,
                    refreshSteps);
    };
    auto a = make();
    a->initialize();
    for (int n = 0; n < 25; ++n) a->step();
    {
        io::Checkpoint c;
        c.state = a->sph().state();
        c.grains = io::GrainCheckpoint{a->dem().grains(), a->dem().state(), a->stepCap()};
        io::writeCheckpoint(file, a->sph().particles(), c);
        a->refreshCouplingNextStep();
    }
    auto b = make();
    io::Checkpoint c = io::readCheckpoint(file, b->sph().particles());
    REQUIRE(c.grains);
    b->dem().grains() = c.grains->grains;
    b->resume(c.state, c.grains->dem, c.grains->stepCap);
    int contacts = 0;
    for (std::size_t k = 0; k < a->dem().grains().size(); ++k) contacts += a->dem().history().count(k);
    REQUIRE(contacts > 0);  // springs exist to be restored
    for (int n = 0; n < 25; ++n) {
        a->step();
        b->step();
    }
    CHECK(a->time() == b->time());
    CHECK(a->dem().grains().x == b->dem().grains().x);
    CHECK(a->dem().grains().v == b->dem().grains().v);
    CHECK(a->dem().grains().w == b->dem().grains().w);
    CHECK(a->sph().particles().x == b->sph().particles().x);
    CHECK(a->sph().particles().rho == b->sph().particles().rho);
    CHECK(a->sph().particles().eps == b->sph().particles().eps);
    CHECK(a->debrisPartForces() == b->debrisPartForces());
    if (model == CouplingModel::LocallyAveraged) {  // the grains' bed is in the fluid: eps < 1 there
        const auto& eps = a->sph().particles().eps;
        CHECK(*std::min_element(eps.begin(), eps.end()) < 0.8);
    }

    // Grain snapshot round trip (positions and radii exact, velocities float32).
    const auto snap = dir.path() / "grains_000000.h5";
    io::writeGrainSnapshot(snap, a->dem().grains(), a->time(), a->stepCount(), 3, {"glass"});
    const io::GrainSnapshot s = io::readGrainSnapshot(snap);
    CHECK(s.time == a->time());
    CHECK(s.materialNames == std::vector<std::string>{"glass"});
    CHECK(s.grains.x == a->dem().grains().x);
    CHECK(s.grains.radius == a->dem().grains().radius);
    CHECK(s.grains.id == a->dem().grains().id);
    for (std::size_t k = 0; k < s.grains.size(); ++k) {
        CHECK(s.grains.v[k].isApprox(a->dem().grains().v[k], 1e-6));
        CHECK(s.grains.contacts[k] == a->dem().grains().contacts[k] + a->dem().grains().wallContacts[k]);
    }
}

TEST_CASE("grain fields list covers every Grains array", "[coupled][io]") {
    dem::Grains G;
    int n = 0;
    sabo::solver::io::forEachGrainField(G, [&](const char*, auto&) { ++n; });
    CHECK(n == io::kGrainFieldCount);
    // Grains holds 6 Vec3 arrays, 3 double, 3 int32 and 1 int64 arrays: 13 vectors.
    CHECK(sizeof(dem::Grains) == 13 * sizeof(std::vector<double>));
}

// The locally averaged coupling (docs/physics.md 4b): the fluid fraction of a lattice that
// fills a tank to its walls is the lattice's everywhere, next to the walls too (the grains'
// mirror images); the fluid seeded among the grains carries eps times its mass; a saturated
// bed at rest keeps the liquid's own hydrostatic pressure and its buoyancy.
TEST_CASE("locally averaged: fluid fraction of a lattice up to the walls, the pores' mass, the bed's hydrostatics",
          "[coupled][porosity]") {
    const double s = 0.004, r = s / 2.2, side = 9 * s, bed = 4 * s, depth = 0.032;  // the fluid's L0 = s
    auto run = tank(side, depth, 0.004, r, {0, 0, 0}, {side, side, bed}, 0.0, 1.0, CouplingModel::LocallyAveraged);
    const auto& P0 = run->sph().particles();
    double seeded = 0;
    for (double m : P0.m) seeded += m;
    run->initialize();
    const Particles& P = run->sph().particles();
    const dem::Grains& G = run->dem().grains();
    const double nominal = 1.0 - dem::sphereVolume(r) / (s * s * s), hc = run->couplingKernel().h();
    double worstWall = 0, worstCorner = 0, mass = 0, solidInFluid = 0;
    int nearWall = 0, inCorner = 0;
    for (std::size_t a = 0; a < P.size(); ++a) {
        mass += P.m[a];
        if (P.x[a].z() > bed - 2.0 * hc) continue;  // the bed's top: the fraction rises to 1 over 2 h_c
        const Vec3& x = P.x[a];
        int walls = 0;  // within 2 h_c of each
        for (double d : {x.x(), x.y(), side - x.x(), side - x.y(), x.z()}) walls += d < 2.0 * hc ? 1 : 0;
        double& worst = walls >= 3 ? worstCorner : worstWall;
        (walls >= 3 ? inCorner : nearWall) += 1;
        worst = std::max(worst, std::abs(P.eps[a] - nominal));
    }
    for (std::size_t k = 0; k < G.size(); ++k) solidInFluid += dem::sphereVolume(G.radius[k]);
    std::cout << "locally averaged: lattice fluid fraction " << nominal << ", largest departure within 2 h_c of one or "
              << "two walls " << worstWall << " (" << nearWall << " particles), of three " << worstCorner << " ("
              << inCorner << ")\n";
    REQUIRE(nearWall > 0);
    REQUIRE(inCorner > 0);
    CHECK(worstWall < 0.01);  // without the images: up to ~0.2 at a wall, more in a corner
    CHECK(worstCorner < 0.01);
    // The pores' fluid: the seeded mass less rho0 times the grains' volume (all inside the fluid).
    const double removed = (seeded - mass) / (1000.0 * solidInFluid);
    std::cout << "locally averaged: mass removed from the pores / rho0 V_grains = " << removed << "\n";
    CHECK(removed == Approx(1.0).epsilon(0.01));

    // A bed at rest in still liquid (grown by 1.1: the lattice's neighbours, and its bottom
    // layer and the floor, just touch): over 10-30 ms (two periods of the start's sloshing) the liquid's pressure,
    // layer by layer, is rho_f g depth (not rho_f g depth / eps in the bed, as the
    // drag_buoyancy model gives), the grains feel rho_f V g upwards, nothing flows.
    auto rest = tank(side, depth, 0.004, r, {0, 0, 0}, {side, side, bed}, 0.0, 1.1, CouplingModel::LocallyAveraged);
    rest->initialize();
    const int layers = int(depth / s);
    std::vector<double> pSum(layers, 0.0), count(layers, 0.0);
    double vmax = 0, lift = 0, weight = 0;
    int samples = 0;
    while (rest->time() < 0.03) {
        rest->step();
        if (rest->time() < 0.01) continue;
        const Particles& Q = rest->sph().particles();
        for (std::size_t a = 0; a < Q.size(); ++a) {
            vmax = std::max(vmax, Q.v[a].norm());
            const int k = std::min(layers - 1, int(Q.x[a].z() / s));
            pSum[k] += Q.p[a];
            count[k] += 1;
        }
        const dem::Grains& H = rest->dem().grains();
        for (std::size_t k = 0; k < H.size(); ++k) {
            lift += H.fExt[k].z();
            weight += 1000.0 * g * dem::sphereVolume(H.radius[k]);
        }
        ++samples;
    }
    REQUIRE(samples > 10);
    double pErr = 0;
    std::cout << "locally averaged bed at rest (bed top " << bed << " m), layer mean pressure / rho_f g depth:";
    for (int k = 0; k + 2 < layers; ++k) {  // not the top two layers: the free surface's kernel deficit
        const double hydro = 1000.0 * g * (depth - (k + 0.5) * s);
        std::cout << " " << pSum[k] / count[k] / hydro;
        pErr = std::max(pErr, std::abs(pSum[k] / count[k] - hydro) / (1000.0 * g * depth));
    }
    std::cout << "\n  largest departure " << pErr << " of the floor's pressure; buoyancy / rho_f V g " << lift / weight
              << "; fluid speed at most " << vmax << " m/s\n";
    CHECK(pErr < 0.05);  // the start's sloshing still rings (+-4 %); drag_buoyancy: up to 1 / eps - 1 = 110 %
    CHECK(lift / weight == Approx(1.0).epsilon(0.05));  // drag_buoyancy: 2.1
    CHECK(vmax < 0.02);
}
