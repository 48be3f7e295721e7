// V3 (docs/validation.md): DEM contact laws against their analytic solutions -- restitution of
// the linear spring-dashpot on a plane and on a sphere, energy and momentum conservation,
// and the 5/7 rule of a sliding sphere that starts to roll.
#include <catch2/catch.hpp>
#include <cmath>
#include <iostream>

#include "DemTestSupport.hpp"
#include "solver/dem/NormalContact.hpp"

using namespace sabo::solver;
using namespace sabo::solver::dem;
using sabo::test::floorSurface;

namespace {

// Sub-step fractions of t_c the restitution tests run at: the production default t_c/20 and
// two refinements. Contacts open and close between steps, an O(h) error in e that grows
// with zeta (the dashpot force jumps on and off); the analytic e is asserted at t_c/100
// and convergence towards it is asserted over the three.
constexpr double stepFractions[] = {0.05, 0.02, 0.01};

DemParams contactParams(double zeta, double stepFraction = 0.05) {
    DemParams p;
    p.step_fraction = stepFraction;
    p.normk = -1.0e4;        // direct K_n = 1e4 N/m
    p.ndamp = zeta;
    p.tdamp = 0.0;
    p.friction = 0.0;
    p.rolling_friction = 0.0;
    p.wall.stiffness = 1.0e4;
    p.wall.damping = zeta;
    p.wall.friction = 0.0;
    p.gravity = Vec3::Zero();  // e is defined for a free impact
    return p;
}

// Steps with the stepper's own critical sub-step until `done` holds (or maxSteps).
template <class Done>
int runUntil(DemStepper& dem, Done done, int maxSteps = 100000) {
    const double h = dem.criticalStep();
    for (int s = 0; s < maxSteps; ++s) {
        dem.advance(h, 1);
        if (done()) return s;
    }
    return -1;
}

}  // namespace

TEST_CASE("restitution of a sphere on a plane matches exp(-zeta pi / sqrt(1 - zeta^2))", "[dem][V3]") {
    for (const double zeta : {0.0, 0.1, 0.3, 0.5, 0.7}) {
      double firstError = 0.0;
      for (const double fraction : stepFractions) {
        DemStepper dem(contactParams(zeta, fraction), {GrainMaterial{}});
        const double r = 0.01, v0 = 0.5;
        dem.grains().add(Vec3(0.0, 0.0, r + 1e-4), Vec3(0.0, 0.0, -v0), r, 2650.0, 0);
        dem.addWalls(floorSurface(0.1, 4));
        dem.initialize();
        bool touched = false;
        const int steps = runUntil(dem, [&] {
            touched = touched || dem.grains().wallContacts[0] > 0;
            return touched && dem.grains().wallContacts[0] == 0;
        });
        REQUIRE(steps > 0);
        const double e = dem.grains().v[0].z() / v0;
        const double expected = restitutionCoefficient(zeta);
        const double error = std::abs(e - expected) / expected;
        std::cout << "V3 plane restitution zeta " << zeta << ", step t_c x " << fraction << ": e = " << e
                  << " (analytic " << expected << ", error " << 100.0 * error << " %)\n";
        CHECK(dem.grains().v[0].x() == 0.0);  // head-on: no tangential force appears
        if (fraction == stepFractions[0]) firstError = error;
        if (fraction == 0.01) {
            CHECK(error < 0.02);
            if (zeta >= 0.3) CHECK(error < 0.5 * firstError);  // converging (below 0.3 both are tiny)
        }
      }
    }
}

TEST_CASE("restitution of two unequal spheres and momentum conservation", "[dem][V3]") {
    for (const double zeta : {0.0, 0.2, 0.5, 0.7}) {
      for (const double fraction : stepFractions) {
        DemStepper dem(contactParams(zeta, fraction), {GrainMaterial{}});
        const double r1 = 0.01, r2 = 0.015;
        Grains& g = dem.grains();
        g.add(Vec3(0, 0, 0), Vec3(0.4, 0, 0), r1, 2650.0, 0);
        g.add(Vec3(r1 + r2 + 1e-4, 0, 0), Vec3(-0.2, 0, 0), r2, 2650.0, 0);
        dem.initialize();
        const Vec3 p0 = sabo::test::momentum(g);
        const double e0 = sabo::test::kineticEnergy(g);
        const double approach = g.v[0].x() - g.v[1].x();
        bool touched = false;
        REQUIRE(runUntil(dem, [&] {
                    touched = touched || g.contacts[0] > 0;
                    return touched && g.contacts[0] == 0;
                }) > 0);
        const double e = (g.v[1].x() - g.v[0].x()) / approach;
        const double expected = restitutionCoefficient(zeta);
        const Vec3 dp = sabo::test::momentum(g) - p0;
        const double pScale = g.m[0] * 0.4 + g.m[1] * 0.2;
        std::cout << "V3 sphere-sphere restitution zeta " << zeta << ", step t_c x " << fraction << ": e = " << e
                  << " (analytic " << expected << ", error " << 100.0 * (e - expected) / expected
                  << " %), momentum error " << dp.norm() / pScale << " (relative)\n";
        CHECK(dp.norm() <= 1e-13 * pScale);
        if (fraction == 0.01) CHECK(e == Approx(expected).epsilon(0.02));
        if (zeta == 0.0) {
            const double e1 = sabo::test::kineticEnergy(g);
            std::cout << "V3 elastic collision, step t_c x " << fraction << ": kinetic energy after/before - 1 = "
                      << e1 / e0 - 1.0 << "\n";
            CHECK(std::abs(e1 / e0 - 1.0) < (fraction == 0.01 ? 2e-4 : 2e-3));
        }
      }
    }
}

TEST_CASE("oblique frictional collisions of many grains conserve linear momentum to round-off", "[dem][V3]") {
    DemParams p = contactParams(0.3);
    p.tdamp = 0.3;
    p.friction = 0.5;
    p.rolling_friction = 0.1;
    DemStepper dem(p, {GrainMaterial{}});
    Grains& g = dem.grains();
    // A 4x4x4 cluster of touching grains with pseudo-random velocities and spins.
    double scale = 0.0;
    for (int k = 0; k < 64; ++k) {
        const Vec3 x(0.021 * (k % 4), 0.021 * ((k / 4) % 4), 0.021 * (k / 16));
        const Vec3 v(std::sin(1.3 * k), std::cos(2.1 * k), std::sin(0.7 * k + 1.0));
        g.add(x, 0.3 * v, 0.01 + 0.001 * (k % 3), 2650.0, 0);
        g.w.back() = Vec3(std::cos(k), std::sin(3.0 * k), 0.5) * 20.0;
        scale += g.m.back() * 0.3 * v.norm();
    }
    dem.initialize();
    const Vec3 p0 = sabo::test::momentum(g);
    int contactsSeen = 0;
    for (int s = 0; s < 2000; ++s) {
        dem.advance(dem.criticalStep(), 1);
        for (std::size_t i = 0; i < g.size(); ++i) contactsSeen += g.contacts[i];
    }
    const double err = (sabo::test::momentum(g) - p0).norm() / scale;
    std::cout << "V3 64-grain frictional cluster: relative momentum error " << err << " after 2000 steps, "
              << contactsSeen / 2 << " contact-steps\n";
    CHECK(contactsSeen > 1000);
    CHECK(err < 1e-13);
}

TEST_CASE("a sphere sliding on a plane ends rolling at 5/7 of its initial speed", "[dem][V3]") {
    // Classical result (e.g. Brilliantov & Poeschel 2004): with Coulomb friction and no
    // rolling resistance, angular momentum about the contact point is conserved, so the
    // final rolling speed is 5/7 v0 whatever mu is.
    for (const double mu : {0.2, 0.6}) {
        DemParams p = contactParams(0.5);
        p.gravity = Vec3(0, 0, -9.81);
        p.wall.friction = mu;
        DemStepper dem(p, {GrainMaterial{}});
        const double r = 0.01, v0 = 1.0;
        Grains& g = dem.grains();
        g.add(Vec3(0, 0, r), Vec3(v0, 0, 0), r, 2650.0, 0);
        dem.addWalls(floorSurface(1.0, 20));
        dem.initialize();
        // Sliding lasts 2 v0 / (7 mu g); run three times as long.
        const double tEnd = 3.0 * 2.0 * v0 / (7.0 * mu * 9.81);
        const double h = dem.criticalStep();
        dem.advance(tEnd, int(std::ceil(tEnd / h)));
        const double vFinal = g.v[0].x(), slip = g.v[0].x() - g.w[0].y() * r;
        std::cout << "V3 slide-to-roll mu " << mu << ": v/v0 = " << vFinal / v0 << " (analytic 5/7 = " << 5.0 / 7.0
                  << "), residual slip " << slip << " m/s\n";
        CHECK(vFinal / v0 == Approx(5.0 / 7.0).epsilon(0.01));
        CHECK(std::abs(slip) < 1e-3 * v0);
    }
}

TEST_CASE("critical step bounds the contact duration of the stiffest pair", "[dem]") {
    DemParams p;  // LS-DYNA scaled stiffness, NORMK 0.01
    DemStepper dem(p, {GrainMaterial{}});
    dem.grains().add(Vec3(0, 0, 0), Vec3::Zero(), 0.002, 2500.0, 0);
    dem.grains().add(Vec3(0.01, 0, 0), Vec3::Zero(), 0.004, 2500.0, 0);
    dem.initialize();
    const Grains& g = dem.grains();
    const double K = GrainMaterial{}.bulkModulus();
    // Every pair type (small-small, small-large, large-large) lasts at least the bound,
    // and the bound is not needlessly small against the shortest of them.
    double shortest = 1e300;
    for (auto [a, b] : {std::pair{0, 0}, {0, 1}, {1, 1}}) {
        const double kn = normalStiffness(p.normk, K, g.radius[a], K, g.radius[b]);
        const double tc = contactDuration(kn, effectiveMass(g.m[a], g.m[b]), 0.0);
        CHECK(dem.contactDuration() <= tc);
        shortest = std::min(shortest, tc);
    }
    CHECK(dem.contactDuration() > 0.5 * shortest);
    CHECK(dem.advance(10.0 * dem.criticalStep()) == 10);
}

TEST_CASE("DEM parameters are validated with the key and the value", "[dem]") {
    DemParams p;
    p.ndamp = 1.2;
    CHECK_THROWS_WITH(DemStepper(p, {GrainMaterial{}}), Catch::Contains("ndamp") && Catch::Contains("1.2"));
    GrainMaterial m;
    m.poisson = 0.5;
    CHECK_THROWS_WITH(DemStepper(DemParams{}, {m}), Catch::Contains("poisson"));
}
