// The basal laws (docs/physics.md 5b, solver/walls/BasalLaw.hpp) one contact at a time: the
// bed area shares sum to the bed area whatever L0, each law's stress is what its formula
// says, it opposes the slip and never reverses it within a step.
#include <catch2/catch.hpp>

#include <cmath>
#include <iostream>

#include "solver/walls/BasalLaw.hpp"

using namespace sabo::solver;

namespace {
BasalLaw law(BasalLawKind k, double mu) {
    BasalLaw b;
    b.law = k;
    b.mu = mu;
    return b;
}
// A particle of a lattice at spacing L0 (2D: volume L0^2 per metre), in the first layer.
basal::Contact contact(double L0, double u, double N, double rho = 1000.0) {
    return {Vec3(u, 0, -0.3), Vec3::UnitZ(), N, rho * L0 * L0, rho, 0.5 * L0, 2 * 1.25 * L0};
}
}  // namespace

TEST_CASE("Bed area shares of a lattice's layers sum to the bed area, for any L0 and h / L0", "[basal]") {
    for (const double ratio : {1.05, 1.25, 1.5})
        for (const double L0 : {0.01, 0.5, 2.0})
            for (const int dim : {2, 3}) {
                // One column of a lattice resting on the wall (its first layer at L0/2, where the
                // penalty contact holds it): bed area per column L0^(dim-1).
                const double volume = std::pow(L0, dim), bed = std::pow(L0, dim - 1);
                double sum = 0;
                for (int k = 0; k < 10; ++k) sum += basal::bedAreaShare(volume, (k + 0.5) * L0, 2 * ratio * L0);
                INFO("h/L0 " << ratio << ", L0 " << L0 << " m, " << dim << "D: " << sum / bed);
                CHECK(sum / bed == Approx(1.0).epsilon(0.005));
            }
}

TEST_CASE("Basal laws: the stress of each formula, against the slip, never reversing it", "[basal]") {
    const double L0 = 0.1, dt = 1e-4, g = 9.81, N = 500.0, u = 2.0;
    const basal::Contact c = contact(L0, u, N);
    const double m = c.m, area = basal::bedAreaShare(m / c.rho, c.distance, c.support);
    auto along = [](const Vec3& f) { return f.x(); };

    CHECK(basal::force(law(BasalLawKind::FreeSlip, 0.5), c, g, 0, dt).norm() == 0.0);
    CHECK(basal::force(law(BasalLawKind::NoSlip, 0.5), c, g, 0, dt).norm() == 0.0);

    const Vec3 coulomb = basal::force(law(BasalLawKind::Coulomb, 0.3), c, g, 0, dt);
    CHECK(along(coulomb) == Approx(-0.3 * N));
    CHECK(coulomb.z() == 0.0);  // tangential only: the normal velocity is not braked

    BasalLaw v = law(BasalLawKind::Voellmy, 0.2);
    v.xi = 500.0;
    CHECK(along(basal::force(v, c, g, 0, dt)) == Approx(-(0.2 * N + c.rho * g * u * u / 500.0 * area)));
    v.cohesion = 2000.0;  // RAMMS: + (1 - mu) C (1 - exp(-N / C)), N a stress here
    const double sigma = N / area;
    CHECK(along(basal::force(v, c, g, 0, dt)) ==
          Approx(-(0.2 * N + c.rho * g * u * u / 500.0 * area + 0.8 * 2000.0 * area * (1 - std::exp(-sigma / 2000.0)))));

    BasalLaw p = law(BasalLawKind::PorePressureCoulomb, 0.6);
    p.pore_pressure_ratio = 0.75;
    CHECK(along(basal::force(p, c, g, 10.0, dt)) == Approx(-0.6 * 0.25 * N));  // T = inf: constant
    p.pore_pressure_relaxation = 5.0;
    CHECK(along(basal::force(p, c, g, 0.0, dt)) == Approx(-0.6 * 0.25 * N));
    CHECK(along(basal::force(p, c, g, 5.0, dt)) == Approx(-0.6 * (1 - 0.75 * std::exp(-1.0)) * N));
    CHECK(along(basal::force(p, c, g, 1e3, dt)) == Approx(-0.6 * N).epsilon(1e-6));

    // Pulled away from the bed (N <= 0): nothing. At rest: nothing.
    CHECK(basal::force(law(BasalLawKind::Coulomb, 0.3), contact(L0, u, -5.0), g, 0, dt).norm() == 0.0);
    CHECK(basal::force(law(BasalLawKind::Coulomb, 0.3), contact(L0, 0.0, N), g, 0, dt).norm() == 0.0);

    // Capped at the force that stops the slip in one step: m u / dt, never more.
    const basal::Contact slow = contact(L0, 1e-4, 1e6);
    const Vec3 capped = basal::force(law(BasalLawKind::Coulomb, 1.0), slow, g, 0, dt);
    CHECK(along(capped) == Approx(-slow.m * 1e-4 / dt));
    CHECK(slow.vRel.x() + dt * along(capped) / slow.m == Approx(0.0).margin(1e-15));

    // Against the slip whatever its direction in the bed's plane.
    basal::Contact oblique = c;
    oblique.vRel = Vec3(-1.0, 1.0, 0.2);
    const Vec3 f = basal::force(law(BasalLawKind::Coulomb, 0.3), oblique, g, 0, dt);
    CHECK(f.normalized().dot(Vec3(-1, 1, 0).normalized()) == Approx(-1.0));
    CHECK(f.norm() == Approx(0.3 * N));
}
