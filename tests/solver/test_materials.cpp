// Murnaghan EOS, MEPH return mapping and Bingham viscosity (docs/physics.md 2, 2.1, 2.2).
#include <catch2/catch.hpp>
#include <cmath>

#include "solver/core/Material.hpp"
#include "solver/sph/BinghamViscosity.hpp"
#include "solver/sph/ElasticPlasticHydro.hpp"
#include "solver/sph/Murnaghan.hpp"
#include "core/Error.hpp"

using namespace sabo::solver;

TEST_CASE("Murnaghan EOS: zero at rho0, bulk modulus, sound speed, cut-off, inverse", "[eos]") {
    MaterialParams m;
    m.rho0 = 1800.0;
    m.c0 = 30.0;
    m.gamma = 7.0;
    CHECK(murnaghan::pressure(m.rho0, m) == 0.0);
    CHECK(m.bulkModulus() == Approx(1800.0 * 900.0 / 7.0));
    // c^2 = dp/drho (the definition of the sound speed), by central differences.
    for (double r : {1.001, 1.01, 1.03}) {  // above rho0: clear of the cut-off kink
        const double rho = r * m.rho0, e = 1e-4;
        const double dpdrho = (murnaghan::pressure(rho + e, m) - murnaghan::pressure(rho - e, m)) / (2 * e);
        CHECK(std::pow(murnaghan::soundSpeed(rho, m), 2) == Approx(dpdrho).epsilon(1e-6));
    }
    // Tension is cut at p_cut (default 0: no tension).
    CHECK(murnaghan::pressure(0.99 * m.rho0, m) == 0.0);
    m.p_cut = -1e3;
    CHECK(murnaghan::pressure(0.5 * m.rho0, m) == -1e3);
    const double rhoTension = 0.9999 * m.rho0;
    CHECK(murnaghan::pressure(rhoTension, m) == Approx(m.bulkModulus() * (std::pow(0.9999, 7.0) - 1.0)));
    CHECK(murnaghan::pressure(rhoTension, m) < 0.0);
    for (double p : {0.0, 1e3, 2.5e5})
        CHECK(murnaghan::pressure(murnaghan::density(p, m), m) == Approx(p).margin(1e-6));
}

TEST_CASE("material validation names the material, the condition and the value", "[eos]") {
    MaterialParams m;
    m.name = "slurry";
    try {
        m.validate("");
        FAIL("c0 = 0 accepted");
    } catch (const sabo::InputError& e) {
        CHECK(std::string(e.what()) == "material 'slurry': expected c0 > 0.0 (got 0)");
    }
    m.c0 = 20;
    m.model = MaterialModel::ElasticPlasticHydro;
    CHECK_THROWS_AS(m.validate("x"), sabo::InputError);  // G missing
    m.shear_modulus = 1e6;
    CHECK_NOTHROW(m.validate("x"));
}

namespace {
MaterialParams meph(double G, double sy, double Eh) {
    MaterialParams m;
    m.model = MaterialModel::ElasticPlasticHydro;
    m.c0 = 50;
    m.shear_modulus = G;
    m.yield_stress = sy;
    m.hardening_modulus = Eh;
    return m;
}
Sym3 pureShear(double gdot) { return Sym3{0, 0, 0, 0.5 * gdot, 0, 0}; }  // D_xy = gdot/2
}  // namespace

TEST_CASE("MEPH: elastic below yield, exact return to the yield surface beyond", "[meph]") {
    const MaterialParams m = meph(1e6, 5e3, 0.0);
    const double dt = 1e-4;
    // Elastic: s_xy = G gdot dt (2 G D_xy dt), below sigma_y / sqrt(3).
    const auto e = elastic_plastic_hydro::update({}, pureShear(10.0), Mat3::Zero(), dt, m);
    CHECK(e.s.xy == Approx(1e6 * 10.0 * dt));
    CHECK(e.epsp == 0.0);
    // Pure shear well beyond yield: trial s_xy = G gdot dt = 1e5 -> sigma_eq* = sqrt(3) 1e5.
    const auto p = elastic_plastic_hydro::update({}, pureShear(1000.0), Mat3::Zero(), dt, m);
    CHECK(elastic_plastic_hydro::equivalentStress(p.s) == Approx(m.yield_stress).epsilon(1e-14));
    CHECK(p.s.xx == 0.0);
    CHECK(p.s.yy == 0.0);
    const double seqTrial = std::sqrt(3.0) * 1e5;
    CHECK(p.epsp == Approx((seqTrial - m.yield_stress) / (3.0 * m.shear_modulus)));
    // Loading on: stays on the surface, direction unchanged.
    const auto q = elastic_plastic_hydro::update(p, pureShear(1000.0), Mat3::Zero(), dt, m);
    CHECK(elastic_plastic_hydro::equivalentStress(q.s) == Approx(m.yield_stress).epsilon(1e-14));
    CHECK(q.s.xy > 0.0);
}

TEST_CASE("MEPH: linear hardening moves the surface by E_h d_eps_p", "[meph]") {
    const MaterialParams m = meph(1e6, 5e3, 2e5);
    const elastic_plastic_hydro::State old{{}, 0.01};
    const auto p = elastic_plastic_hydro::update(old, pureShear(1000.0), Mat3::Zero(), 1e-4, m);
    const double deps = p.epsp - old.epsp;
    CHECK(deps > 0.0);
    const double sy = m.yield_stress + m.hardening_modulus * p.epsp;
    CHECK(elastic_plastic_hydro::equivalentStress(p.s) == Approx(sy).epsilon(1e-14));
    // Consistency: sigma_eq* - 3 G d_eps = new yield stress (radial return identity).
    const double seqTrial = std::sqrt(3.0) * 1e5;
    CHECK(seqTrial - 3.0 * m.shear_modulus * deps == Approx(sy).epsilon(1e-12));
}

TEST_CASE("MEPH: a pure spin rotates the stress (Jaumann rate) without changing its magnitude", "[meph]") {
    const MaterialParams m = meph(1e6, 1e9, 0.0);
    elastic_plastic_hydro::State st{{1e3, -1e3, 0, 0, 0, 0}, 0};
    Mat3 W = Mat3::Zero();
    const double w = 2.0;  // rad/s about z
    W(0, 1) = -w;
    W(1, 0) = w;
    const double dt = 1e-5;
    const int n = 1000;
    for (int k = 0; k < n; ++k) st = elastic_plastic_hydro::update(st, Sym3{}, W, dt, m);
    // Rotating diag(1,-1) by angle theta = w t gives xx = cos(2 theta), xy = sin(2 theta).
    const double th = w * dt * n;
    CHECK(st.s.xx == Approx(1e3 * std::cos(2 * th)).epsilon(1e-3));
    CHECK(st.s.xy == Approx(1e3 * std::sin(2 * th)).epsilon(1e-3));
    CHECK(std::sqrt(st.s.ddot() / 2.0) == Approx(1e3).epsilon(1e-4));  // first-order scheme drift O(dt)
    CHECK(std::abs(st.s.trace()) < 1e-9);
}

TEST_CASE("Bingham-Papanastasiou viscosity limits", "[bingham]") {
    MaterialParams m;
    m.mu = 0.1;
    m.tau_y = 50.0;
    m.papanastasiou_m = 200.0;
    m.mu_max = 1e6;
    // High shear rate: mu_eff -> mu + tau_y / gdot (Bingham).
    CHECK(bingham::effectiveViscosity(100.0, m) == Approx(0.1 + 50.0 / 100.0).epsilon(1e-12));
    // Zero shear rate: finite limit mu + tau_y m.
    CHECK(bingham::effectiveViscosity(0.0, m) == Approx(0.1 + 50.0 * 200.0));
    m.mu_max = 100.0;
    CHECK(bingham::effectiveViscosity(0.0, m) == 100.0);
    // Newtonian simple shear: s_xy = 2 mu D_xy = mu gdot.
    MaterialParams n;
    double mu = 0;
    const Sym3 s = bingham::stress(Sym3{0, 0, 0, 0.5 * 4.0, 0, 0}, n, &mu);
    CHECK(s.xy == Approx(n.mu * 4.0));
    CHECK(mu == n.mu);
}
