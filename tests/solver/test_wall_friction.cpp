// Coulomb friction of the slurry on a wall (PHYSICS.md 5, solver/coupling/WallFriction.hpp):
// a stiff elastic-plastic block (MEPH, far below yield, so it moves as one body) on a flat
// free-slip floor with gravity tilted by theta. The floor's push is mostly the mirror
// images' pressure; Coulomb friction must act on all of it. A sliding block then
// accelerates at g (sin theta - mu cos theta) (the textbook block on an incline), and a
// block with mu > tan theta stays where it is.
#include <catch2/catch.hpp>

#include <cmath>
#include <iostream>

#include "solver/Solver.hpp"
#include "solver/core/ParticleFill.hpp"

using namespace sabo;
using solver::Vec3;

namespace {

constexpr double g = 9.81;
constexpr double theta = 20.0 * M_PI / 180.0;  // tan theta = 0.364

struct Slide {
    double acceleration;  // m/s^2, mean over 0.2-0.5 s, from the centre-of-mass speed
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

// 2D block 0.4 m x 0.1 m at L0 0.02 m (100 particles) on a floor 4 m long.
Slide slide(double mu) {
    const double L0 = 0.02;
    solver::SolverConfig c;
    c.dim = 2;
    c.particle_spacing = L0;
    c.h_over_L0 = 1.3;
    c.gravity = Vec3(g * std::sin(theta), 0.0, -g * std::cos(theta));
    c.contact.friction = mu;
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
    solver::setHydrostatic(s.particles(), 0, m, 0.1, g * std::cos(theta));
    s.addWalls(solver::openBox({-1.0, -L0, 0}, {3.0, L0, 1.0}, 2), "floor");
    s.initialize();
    Slide out{0, 0, 1e9};
    const double x0 = meanX(s.particles());
    double v1 = 0, t1 = 0;
    while (s.time() < 0.5) {
        s.step();
        for (const Vec3& x : s.particles().x) out.lowestZ = std::min(out.lowestZ, x.z());
        if (t1 == 0 && s.time() >= 0.2) t1 = s.time(), v1 = meanVx(s.particles());
    }
    out.acceleration = (meanVx(s.particles()) - v1) / (s.time() - t1);
    out.travel = meanX(s.particles()) - x0;
    return out;
}

}  // namespace

TEST_CASE("Coulomb wall friction: a block slides at g (sin theta - mu cos theta), or holds when mu > tan theta",
          "[friction]") {
    for (double mu : {0.0, 0.2}) {
        const Slide r = slide(mu);
        const double expected = g * (std::sin(theta) - mu * std::cos(theta));
        const double error = std::abs(r.acceleration - expected) / expected;
        std::cout << "wall friction mu " << mu << ": acceleration " << r.acceleration << " m/s2 against "
                  << expected << " (" << 100 * error << " %), lowest centre " << r.lowestZ << " m\n";
        CHECK(error < 0.05);
        CHECK(r.lowestZ > 0.0);  // nothing through the floor
    }
    // mu = 0.5 > tan 20 deg: held. Free sliding would travel g sin(theta) t^2 / 2 = 0.42 m.
    const Slide held = slide(0.5);
    std::cout << "wall friction mu 0.5: travel " << held.travel << " m, acceleration " << held.acceleration
              << " m/s2 (held: 0)\n";
    CHECK(std::abs(held.travel) < 0.005);
    CHECK(std::abs(held.acceleration) < 0.05);
}
