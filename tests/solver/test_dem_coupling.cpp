// V4 (docs/validation.md): SPH-DEM coupling units on prescribed fluids -- drag law limits, the
// terminal settling velocity of a grain, buoyancy at mid-depth and on the bottom of a tank,
// porosity of a packed lattice, and Newton's third law of the coupling to round-off.
#include <catch2/catch.hpp>
#include <cmath>
#include <iostream>
#include <numbers>
#include <random>

#include "solver/coupling/GrainFluidForces.hpp"
#include "solver/dem/DemStepper.hpp"

using namespace sabo::solver;
using namespace sabo::solver::coupling;
using dem::Grains;

namespace {

constexpr double g = 9.81;

// Fluid particles of density rho on a cubic lattice of spacing L0 filling [lo, hi], at rest,
// with the hydrostatic pressure rho g (zTop - z).
Particles hydrostaticLattice(const Vec3& lo, const Vec3& hi, double L0, double rho, double zTop) {
    Particles P;
    const Vec3 n = ((hi - lo) / L0).array().floor();
    for (int k = 0; k < int(n.z()); ++k)
        for (int j = 0; j < int(n.y()); ++j)
            for (int i = 0; i < int(n.x()); ++i) {
                const Vec3 x = lo + L0 * Vec3(i + 0.5, j + 0.5, k + 0.5);
                P.add(x, Vec3::Zero(), rho * L0 * L0 * L0, rho, 0);
                P.p.back() = rho * g * (zTop - x.z());
            }
    return P;
}

struct Sampler {
    Kernel kernel;
    CellGrid sphGrid, grainGrid;
    KernelPairs pairs, grainPairs;
    FluidAtGrains at;
    std::vector<Vec3> force;
    SamplingParams sampling;
    GrainFluidParams forces;

    explicit Sampler(double h) : kernel(KernelType::CubicSpline, 3, h) {}
    void run(const Particles& P, const Grains& G, double mu) {
        sphGrid.build(P.x, kernel.support());
        grainGrid.build(G.x, kernel.support());
        pairs.build(P.x, sphGrid, G.x, kernel, true);
        grainPairs.build(G.x, grainGrid, G.x, kernel, false);
        sampleFluidAtGrains(P, pairs, G, grainPairs, kernel, {mu}, sampling, at);
        grainFluidForces(G, at, forces, force);
    }
};

double grainVolume(double d) { return std::numbers::pi * d * d * d / 6.0; }

// Terminal velocity from the drag law alone: F_d(v) = (rho_s - rho_f) V g, by bisection.
double terminalVelocity(const DragInput& in, double rhoSolid) {
    const double V = grainVolume(in.diameter), weight = (rhoSolid - in.rhoFluid) * V * g;
    double lo = 0.0, hi = 100.0;
    for (int it = 0; it < 200; ++it) {
        const double v = 0.5 * (lo + hi);
        (dragCoefficientPerSolidFraction(in, v) * V * v < weight ? lo : hi) = v;
    }
    return 0.5 * (lo + hi);
}

// A grain released from rest in a still, hydrostatic fluid that is carried along with it
// (a prescribed uniform fluid: the lattice is re-centred on the grain each step, pressure
// following z). Returns the settling speed after `steps` steps of dt.
double settle(double d, double rhoSolid, double rhoFluid, double mu, double sphericity, double h, double dt,
              int steps, double* porosityOut) {
    dem::DemStepper stepper(dem::DemParams{}, {dem::GrainMaterial{}});
    Grains& G = stepper.grains();
    G.add(Vec3::Zero(), Vec3::Zero(), 0.5 * d, rhoSolid, 0);
    stepper.initialize();
    const double L0 = h / 1.25, half = 3.0 * h;
    Sampler s(h);
    s.forces.sphericity = sphericity;
    for (int step = 0; step < steps; ++step) {
        const Vec3 c = G.x[0];
        // Lattice offset by a quarter spacing so the grain never sits on a lattice node.
        const Particles P = hydrostaticLattice(c - Vec3::Constant(half) + Vec3::Constant(0.25 * L0),
                                               c + Vec3::Constant(half), L0, rhoFluid, 0.0);
        s.run(P, G, mu);
        G.fExt[0] = s.force[0];
        stepper.advance(dt, 1);
    }
    *porosityOut = s.at.porosity[0];
    return -G.v[0].z();
}

}  // namespace

TEST_CASE("Brown-Lawler C_d has the Stokes limit and the single-sphere drag at eps = 1", "[dem][V4]") {
    CHECK(brownLawlerCd(1e-6) * 1e-6 == Approx(24.0).epsilon(1e-4));
    // Standard drag curve (e.g. Clift, Grace & Weber 1978, table 5.2): C_d(1000) ~ 0.47.
    CHECK(brownLawlerCd(1000.0) == Approx(0.47).epsilon(0.03));
    const DragInput in{1.0, 0.003, 1.0, 1000.0, 1e-3};
    const double slip = 0.2, re = 1000.0 * slip * 0.003 / 1e-3;
    const double single = 0.5 * brownLawlerCd(re) * 1000.0 * std::numbers::pi * 0.003 * 0.003 / 4.0 * slip * slip;
    CHECK(dragCoefficientPerSolidFraction(in, slip) * grainVolume(0.003) * slip == Approx(single).epsilon(1e-12));
    // No slip: finite coefficient (Stokes), zero force.
    CHECK(std::isfinite(dragCoefficientPerSolidFraction(in, 0.0)));
}

TEST_CASE("a grain settles at the Stokes velocity in a viscous fluid", "[dem][V4]") {
    const double d = 1e-3, rs = 2650.0, rf = 1000.0, mu = 1.0;
    double eps = 0.0;
    // Particle relaxation time rho_s d^2 / (18 mu) = 0.15 ms: 3 ms is 20 of them.
    const double v = settle(d, rs, rf, mu, 1.0, 0.004, 2e-5, 150, &eps);
    CHECK(eps == Approx(lonePorosity(Kernel(KernelType::CubicSpline, 3, 0.004), d)).epsilon(1e-12));
    const double stokes = (rs - rf) * g * d * d / (18.0 * mu);
    const double law = terminalVelocity({eps, d, 1.0, rf, mu}, rs);
    std::cout << "V4 Stokes settling: v = " << v << " m/s, Stokes " << stokes << " (error "
              << 100 * (v / stokes - 1) << " %), drag law at eps " << eps << ": " << law << "\n";
    CHECK(v == Approx(law).epsilon(0.01));
    CHECK(v == Approx(stokes).epsilon(0.02));
}

TEST_CASE("grains settle in water at the terminal velocity of the drag law", "[dem][V4]") {
    // V6's grains (d = 2.7 mm, rho 2500) in water, spheres and the paper's sphericity 0.667.
    for (const double phi : {1.0, 0.667}) {
        const double d = 2.7e-3, rs = 2500.0, rf = 1000.0, mu = 1e-3;
        double eps = 0.0;
        const double v = settle(d, rs, rf, mu, phi, 0.01, 2e-4, 2500, &eps);
        const double law = terminalVelocity({eps, d, phi, rf, mu}, rs);
        const double re = eps * rf * law * phi * d / mu;
        std::cout << "V4 terminal velocity d 2.7 mm, phi " << phi << ": v = " << v << " m/s, drag law " << law
                  << " (Re " << re << ", eps " << eps << "), error " << 100 * (v / law - 1) << " %\n";
        CHECK(v == Approx(law).epsilon(0.05));
    }
}

TEST_CASE("a grain at rest feels buoyancy rho_f V g at mid-depth and on the tank bottom", "[dem][V4]") {
    const double L0 = 0.002, h = 1.25 * L0, H = 0.05, rf = 1000.0, d = 0.004;
    const Particles P = hydrostaticLattice(Vec3(0, 0, 0), Vec3(0.03, 0.03, H), L0, rf, H);
    Grains G;
    G.add(Vec3(0.0151, 0.0149, 0.5 * H), Vec3::Zero(), 0.5 * d, 2650.0, 0);  // mid-depth
    G.add(Vec3(0.0049, 0.0151, 0.5 * d), Vec3::Zero(), 0.5 * d, 2650.0, 0);  // resting on the bottom z = 0
    const double expected = rf * grainVolume(d) * g;
    for (auto scheme : {PressureGradient::LinearFit, PressureGradient::ShepardDifference, PressureGradient::GatedFit}) {
        Sampler s(h);
        s.sampling.pressure_gradient = scheme;
        s.run(P, G, 1e-3);
        const bool fit = scheme != PressureGradient::ShepardDifference;  // the gate lets the fit act here
        const char* name = scheme == PressureGradient::LinearFit          ? "linear fit"
                           : scheme == PressureGradient::ShepardDifference ? "Shepard difference"
                                                                           : "gated fit";
        for (int k = 0; k < 2; ++k) {
            const double fz = s.force[k].z(), err = fz / expected - 1.0;
            std::cout << "V4 buoyancy (" << name << ", "
                      << (k == 0 ? "mid-depth" : "on the bottom") << "): " << fz << " N vs rho_f V g " << expected
                      << " (error " << 100 * err << " %), lateral " << s.force[k].head<2>().norm() << " N\n";
            if (fit) {
                CHECK(std::abs(err) < 0.05);
                CHECK(s.force[k].head<2>().norm() < 0.01 * expected);
            }
            if (!fit && k == 0) CHECK(std::abs(err) < 0.05);  // the plain form is fine away from walls
        }
    }
}

// The Yohutagawa proportions at L0 2 m (grains of d ~ L0, h_c = 1.6 L0, slurry 3 L0 deep): a
// grain on the bed sees a kernel cut by the bed below and the free surface above. The linear
// fit stays exact; the Shepard difference, which the Yohutagawa case uses because the fit threw
// its grains at the first contact (README "Terrain runs"), gives a third of the buoyancy:
// measured here, so the case's limitation is stated by a test (data/yohutagawa/sensitivity).
TEST_CASE("a grain on the bed of a layer three particles deep: the linear fit's buoyancy is rho_f V g, the "
          "Shepard difference's a third of it",
          "[dem][V4]") {
    const double L0 = 0.002, d = 1.05 * L0, h = 1.6 * L0, H = 3 * L0, rf = 1650.0;
    const Particles P = hydrostaticLattice(Vec3(0, 0, 0), Vec3(0.04, 0.04, H), L0, rf, H);
    Grains G;
    G.add(Vec3(0.0201, 0.0199, 0.5 * d), Vec3::Zero(), 0.5 * d, 2500.0, 0);
    const double expected = rf * grainVolume(d) * g;
    double plain = 0, fit = 0, gated = 0;
    for (auto scheme : {PressureGradient::ShepardDifference, PressureGradient::LinearFit, PressureGradient::GatedFit}) {
        Sampler s(h);
        s.sampling.pressure_gradient = scheme;
        s.run(P, G, 1e-3);
        (scheme == PressureGradient::ShepardDifference ? plain : scheme == PressureGradient::LinearFit ? fit : gated) =
            s.force[0].z();
        CHECK(s.force[0].head<2>().norm() < 0.01 * expected);
    }
    std::cout << "V4 buoyancy on the bed of a 3 L0 layer: linear fit " << fit << " N (error "
              << 100 * (fit / expected - 1) << " %), gated fit " << gated << " N (error "
              << 100 * (gated / expected - 1) << " %), Shepard difference " << plain << " N (error "
              << 100 * (plain / expected - 1) << " %) vs rho_f V g " << expected << " N\n";
    CHECK(std::abs(fit / expected - 1) < 1e-6);
    CHECK(std::abs(gated / expected - 1) < 1e-6);  // the layer spans the kernel enough for the gate
    CHECK(plain / expected == Approx(1.0 / 3.0).margin(0.05));
}

TEST_CASE("porosity of a simple cubic packing is 1 - pi/6", "[dem][V4]") {
    const double s = 0.004, h = 1.2 * s;
    Grains G;
    for (int k = 0; k < 9; ++k)
        for (int j = 0; j < 9; ++j)
            for (int i = 0; i < 9; ++i) G.add(Vec3(i, j, k) * s, Vec3::Zero(), 0.5 * s, 2650.0, 0);
    Particles P = hydrostaticLattice(Vec3::Zero(), Vec3::Constant(8 * s), s, 1000.0, 1.0);
    Sampler sm(h);
    sm.run(P, G, 1e-3);
    const double centre = sm.at.porosity[4 * 81 + 4 * 9 + 4], expected = 1.0 - std::numbers::pi / 6.0;
    std::cout << "V4 porosity of a cubic packing: " << centre << " (analytic " << expected << ")\n";
    CHECK(centre == Approx(expected).epsilon(0.02));
    CHECK(sm.at.porosity[0] > centre);  // a corner grain sees fewer neighbours
}

TEST_CASE("coupling forces on grains and fluid cancel to round-off", "[dem][V4]") {
    std::mt19937 rng(4);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    const double L = 0.02, L0 = 0.001, h = 1.3 * L0;
    Particles P;
    for (int a = 0; a < 4000; ++a) {
        P.add(Vec3(u(rng), u(rng), u(rng)) * L, Vec3(u(rng) - 0.5, u(rng) - 0.5, u(rng) - 0.5), 1e-6 * (0.8 + 0.4 * u(rng)),
              1000.0 * (0.98 + 0.04 * u(rng)), 0);
        P.p.back() = 1e4 * u(rng);
    }
    Grains G;
    for (int k = 0; k < 60; ++k)
        G.add(Vec3(u(rng), u(rng), u(rng)) * L, Vec3(u(rng) - 0.5, u(rng), 0.0), 0.0005 + 0.0005 * u(rng), 2500.0, 0);
    Sampler s(h);
    s.forces.sphericity = 0.667;
    s.run(P, G, 1e-3);
    std::vector<Vec3> accel(P.size(), Vec3::Zero()), sum;
    addReactionToFluid(P, s.pairs, s.grainGrid, s.at, s.force, sum, accel);
    Vec3 onGrains = Vec3::Zero(), onFluid = Vec3::Zero();
    double scale = 0.0;
    int dense = 0;
    for (std::size_t k = 0; k < G.size(); ++k) {
        onGrains += s.force[k];
        scale += s.force[k].norm();
        dense += s.at.porosity[k] < ergunPorosityLimit;
    }
    for (std::size_t a = 0; a < P.size(); ++a) onFluid += P.m[a] * accel[a];
    const double err = (onGrains + onFluid).norm() / scale;
    std::cout << "V4 coupling momentum: |sum F_grains + sum m a_fluid| / sum |F| = " << err << " (" << dense
              << " of 60 grains in the Ergun regime)\n";
    CHECK(scale > 0.0);
    CHECK(err < 1e-13);
}
