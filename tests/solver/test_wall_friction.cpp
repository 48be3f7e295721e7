// Coulomb friction of the slurry on a wall (docs/physics.md 5b, solver/walls/BasalLaw.hpp):
// a stiff elastic-plastic block (MEPH, far below yield, so it moves as one body) on a flat
// free-slip floor with gravity tilted by theta. The floor's push is mostly the mirror
// images' pressure; Coulomb friction must act on all of it. A sliding block then
// accelerates at g (sin theta - mu cos theta) (the textbook block on an incline), and a
// block with mu > tan theta stays where it is. With velocity weakening (Lucas et al. 2014)
// the block's speed follows dv/dt = g (sin theta - mu(v) cos theta), integrated here by RK4.
#include <catch2/catch.hpp>

#include <cmath>
#include <iostream>

#include "solver/Solver.hpp"
#include "solver/core/HydrostaticStart.hpp"
#include "solver/core/ParticleFill.hpp"

using namespace sabo;
using solver::Vec3;

namespace {

constexpr double g = 9.81;
constexpr double theta = 20.0 * M_PI / 180.0;  // tan theta = 0.364

struct Slide {
    double acceleration;  // m/s^2, mean over 0.2-0.5 s, from the centre-of-mass speed
    double speed02;       // m/s, centre-of-mass speed along x at 0.2 s
    double speed;         // m/s, the same at 0.5 s
    double travel;        // m, centre-of-mass displacement along x at 0.5 s
    double lowestZ;       // m, least particle centre height over the run
};

double meanVx(const solver::Particles& P) {
    double mv = 0, m = 0;
    for (std::size_t i = 0; i < P.size(); ++i) mv += P.m[i] * P.v[i].x(), m += P.m[i];
    return mv / m;
}
double meanX(const solver::Particles& P) {
    double mx = 0, m = 0;
    for (std::size_t i = 0; i < P.size(); ++i) mx += P.m[i] * P.x[i].x(), m += P.m[i];
    return mx / m;
}

// 2D block 0.4 m x 0.1 m at L0 0.02 m (100 particles) on a floor 4 m long, launched
// down the slope at v0.
Slide slide(const solver::BasalLaw& law, double v0 = 0.0) {
    const double L0 = 0.02;
    solver::SolverConfig c;
    c.dim = 2;
    c.particle_spacing = L0;
    c.h_over_L0 = 1.3;
    c.av_alpha = 0.5;  // damps the block's elastic ringing
    c.gravity = Vec3(g * std::sin(theta), 0.0, -g * std::cos(theta));
    c.contact.basal = law;
    solver::MaterialParams m;
    m.name = "block";
    m.model = solver::MaterialModel::ElasticPlasticHydro;
    m.rho0 = 1650.0;
    m.c0 = 30.0;              // 10 x the speeds reached (< 2 m/s)
    m.mu = 0.11;
    m.shear_modulus = 2.0e5;  // Pa: stiff enough to move as one body
    m.yield_stress = 1.0e5;   // Pa, 60 x the largest stress (rho g H = 1.6 kPa): no yield
    solver::Solver s(c, {m});
    solver::fillBox(s.particles(), {0, 0, 0}, {0.4, 0, 0.1}, L0, 2, 0, m);
    solver::setHydrostatic(s.particles(), 0, s.particles().size(), m, g * std::cos(theta), Vec3::UnitZ(), 0.1);
    for (Vec3& v : s.particles().v) v.x() = v0;
    s.addWalls(solver::openBox({-1.0, -L0, 0}, {3.0, L0, 1.0}, 2), "floor");
    s.initialize();
    Slide out{0, 0, 0, 0, 1e9};
    const double x0 = meanX(s.particles());
    double v1 = 0, t1 = 0;
    while (s.time() < 0.5) {
        s.step();
        for (const Vec3& x : s.particles().x) out.lowestZ = std::min(out.lowestZ, x.z());
        if (t1 == 0 && s.time() >= 0.2) t1 = s.time(), v1 = meanVx(s.particles());
    }
    out.speed02 = v1;
    out.speed = meanVx(s.particles());
    out.acceleration = (out.speed - v1) / (s.time() - t1);
    out.travel = meanX(s.particles()) - x0;
    return out;
}

solver::BasalLaw coulomb(double mu) {
    solver::BasalLaw c;
    c.law = solver::BasalLawKind::Coulomb;
    c.mu = mu;
    return c;
}

// The rigid block's speed at t from dv/dt = g (sin theta - mu(v) cos theta), held at 0 once
// it stops (mu(0) > tan theta): RK4 at 1e-5 s.
double blockSpeed(const solver::BasalLaw& c, double v0, double t) {
    auto mu = [&](double v) { return c.mu_weakened + (c.mu - c.mu_weakened) / (1.0 + std::abs(v) / c.weakening_speed); };
    auto a = [&](double v) { return g * (std::sin(theta) - mu(v) * std::cos(theta)); };
    const double dt = 1e-5;
    double v = v0;
    for (double s = 0; s < t - 0.5 * dt; s += dt) {
        const double k1 = a(v), k2 = a(v + 0.5 * dt * k1), k3 = a(v + 0.5 * dt * k2), k4 = a(v + dt * k3);
        v += dt / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
        if (v <= 0.0) return 0.0;
    }
    return v;
}

}  // namespace

TEST_CASE("Coulomb wall friction: a block slides at g (sin theta - mu cos theta), or holds when mu > tan theta",
          "[friction]") {
    for (double mu : {0.0, 0.2}) {
        const Slide r = slide(coulomb(mu));
        const double expected = g * (std::sin(theta) - mu * std::cos(theta));
        const double error = std::abs(r.acceleration - expected) / expected;
        std::cout << "wall friction mu " << mu << ": acceleration " << r.acceleration << " m/s2 against "
                  << expected << " (" << 100 * error << " %), lowest centre " << r.lowestZ << " m\n";
        CHECK(error < 0.05);
        CHECK(r.lowestZ > 0.0);  // nothing through the floor
    }
    // mu = 0.5 > tan 20 deg: held. Free sliding would travel g sin(theta) t^2 / 2 = 0.42 m.
    const Slide held = slide(coulomb(0.5));
    std::cout << "wall friction mu 0.5: travel " << held.travel << " m, acceleration " << held.acceleration
              << " m/s2 (held: 0)\n";
    CHECK(std::abs(held.travel) < 0.005);
    CHECK(std::abs(held.acceleration) < 0.05);
}

TEST_CASE("Velocity-weakening wall friction: a block at rest is held, a fast one runs away and a slow one "
          "stops, as dv/dt = g (sin theta - mu(v) cos theta)",
          "[friction]") {
    // mu 0.5 at rest, 0.1 when fast, U_w 1 m/s: mu(v*) = tan 20 deg at v* = 0.52 m/s, an
    // unstable balance. Faster, the block runs away; slower, it stops and is held.
    solver::BasalLaw c = coulomb(0.5);
    c.mu_weakened = 0.1;
    c.weakening_speed = 1.0;
    const Slide rest = slide(c);
    std::cout << "weakening friction, at rest: travel " << rest.travel << " m (held: 0)\n";
    CHECK(std::abs(rest.travel) < 0.005);

    const Slide fast = slide(c, 1.0);
    const double fastExpected = blockSpeed(c, 1.0, 0.5);
    std::cout << "weakening friction, launched at 1 m/s: " << fast.speed << " m/s at 0.5 s against " << fastExpected
              << " (" << 100 * std::abs(fast.speed / fastExpected - 1) << " %)\n";
    CHECK(fastExpected > 1.3);  // runs away
    CHECK(fast.speed == Approx(fastExpected).epsilon(0.02));
    CHECK(fast.lowestZ > 0.0);

    // Launched at 0.3 m/s it brakes, harder as it slows; the reference stops at 0.42 s. The
    // block's elastic ringing (slip speeds of +-0.05 m/s about the mean) then weakens mu
    // below its value at rest, so it creeps on instead of stopping dead: slower than the
    // case's rest speed (0.1 m/s), not 0.
    const Slide slow = slide(c, 0.3);
    const double slowExpected = blockSpeed(c, 0.3, 0.2);
    std::cout << "weakening friction, launched at 0.3 m/s: " << slow.speed02 << " m/s at 0.2 s against "
              << slowExpected << " (" << 100 * std::abs(slow.speed02 / slowExpected - 1) << " %), " << slow.speed
              << " m/s at 0.5 s (reference: stopped)\n";
    CHECK(blockSpeed(c, 0.3, 0.5) == 0.0);
    CHECK(slow.speed02 == Approx(slowExpected).epsilon(0.1));
    CHECK(std::abs(slow.speed) < 0.1);
}

TEST_CASE("Pore-pressure Coulomb bed: a block slides at g (sin theta - mu (1 - lambda) cos theta), and stops as "
          "the pore pressure relaxes",
          "[friction]") {
    // mu 0.6 > tan 20 deg, lambda0 2/3: mu (1 - lambda0) = 0.2 < tan theta, so it slides
    // like the Coulomb block at mu 0.2.
    solver::BasalLaw c = coulomb(0.6);
    c.law = solver::BasalLawKind::PorePressureCoulomb;
    c.pore_pressure_ratio = 2.0 / 3.0;
    const Slide wet = slide(c);
    const double expected = g * (std::sin(theta) - 0.2 * std::cos(theta));
    std::cout << "pore-pressure Coulomb, lambda 2/3: acceleration " << wet.acceleration << " m/s2 against " << expected
              << " (" << 100 * std::abs(wet.acceleration / expected - 1) << " %)\n";
    CHECK(wet.acceleration == Approx(expected).epsilon(0.05));
    // Relaxing over T = 0.1 s, mu (1 - lambda) rises past tan theta at t = 0.06 s: the block
    // (launched at 0.2 m/s) stops within a few cm, where the wet bed would carry it 0.29 m.
    c.pore_pressure_relaxation = 0.1;
    const Slide drained = slide(c, 0.2);
    std::cout << "pore-pressure Coulomb, relaxing over 0.1 s: travel " << drained.travel << " m, speed " << drained.speed
              << " m/s at 0.5 s (stopped)\n";
    CHECK(std::abs(drained.speed) < 0.05);  // at rest but for the elastic block's ringing (+-0.05 m/s)
    CHECK(drained.travel < 0.08);
}

TEST_CASE("Velocity-weakening wall friction rejects mu_w above mu and a non-positive U_w", "[friction]") {
    solver::SolverConfig c;
    c.particle_spacing = 0.02;
    c.contact.basal = coulomb(0.2);
    c.contact.basal.mu_weakened = 0.3;
    CHECK_THROWS_WITH(c.validate("solver"), Catch::Contains("contact.basal") &&
                                                Catch::Contains("mu_weakened <= mu") && Catch::Contains("0.3"));
    c.contact.basal.mu_weakened = 0.1;
    c.contact.basal.weakening_speed = 0.0;
    CHECK_THROWS_WITH(c.validate("solver"), Catch::Contains("weakening_speed > 0.0"));
    c.contact.basal.weakening_speed = 2.0;
    CHECK_NOTHROW(c.validate("case.toml: simulate"));
}
