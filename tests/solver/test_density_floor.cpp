// Density floor of the pair terms (solver/sph/DensityFloor.hpp). A block of particles
// expanding uniformly (v = e x, no gravity, no walls, p = 0 throughout, so nothing changes
// their paths) separates into isolated particles: the continuity scheme leaves each with
// rho_i(0) - sum_{j != i} m_j W_ij(0), far below rho0 (the mechanism that thinned the
// Yohutagawa splash particles), with or without the floor. A stressed pair, one of them
// thinned to 3% of rho0, shows what the floor changes: the pair force.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <map>

#include "solver/Solver.hpp"
#include "solver/core/ParticleFill.hpp"
#include "solver/sph/DensityFloor.hpp"
#include "solver/sph/Murnaghan.hpp"

using namespace sabo;
using solver::Vec3;

namespace {
solver::MaterialParams water() {
    solver::MaterialParams m;
    m.rho0 = 1000.0;
    m.c0 = 10.0;
    m.mu = 0.0;
    return m;
}

// 3D, h = 1.25 L0, no gravity, the density floor on or off.
solver::SolverConfig gravityFree(double L0, bool floor) {
    solver::SolverConfig c;
    c.dim = 3;
    c.particle_spacing = L0;
    c.h_over_L0 = 1.25;
    c.gravity = Vec3::Zero();
    c.density_floor = floor;
    return c;
}

struct Expansion {
    std::map<std::int64_t, double> rho0, predicted, final;  // by id
    double massBefore = 0, massAfter = 0, minRho = 1e300;
    double volumeAfter = 0;  // sum of Solver::particleVolumes() at the end, m^3
};

// 5 x 5 x 5 block, L0 0.1 m, expanding at rate e until the spacing exceeds 2h.
Expansion expand(bool floor) {
    const solver::SolverConfig c = gravityFree(0.1, floor);
    solver::Solver s(c, {water()});
    solver::fillBox(s.particles(), Vec3(-0.25, -0.25, -0.25), Vec3(0.25, 0.25, 0.25), c.particle_spacing, 3, 0,
                    water());
    auto& P = s.particles();
    const double e = 1.0;  // 1/s
    for (std::size_t i = 0; i < P.size(); ++i) P.v[i] = e * P.x[i];
    Expansion out;
    const auto& K = s.kernel();
    for (std::size_t i = 0; i < P.size(); ++i) {
        double others = 0;
        for (std::size_t j = 0; j < P.size(); ++j)
            if (j != i) others += P.m[j] * K.W((P.x[i] - P.x[j]).norm());
        out.rho0[P.id[i]] = P.rho[i];
        out.predicted[P.id[i]] = P.rho[i] - others;
        out.massBefore += P.m[i];
    }
    s.initialize();
    // Spacing L0 (1 + e t) > 2h = 2.5 L0 after t = 1.5 / e; run a little past it.
    while (s.time() < 1.6 / e) {
        s.step();
        for (double r : P.rho) out.minRho = std::min(out.minRho, r);
    }
    for (std::size_t i = 0; i < P.size(); ++i) {
        out.final[P.id[i]] = P.rho[i];
        out.massAfter += P.m[i];
    }
    for (double v : s.particleVolumes()) out.volumeAfter += v;
    return out;
}
}  // namespace

TEST_CASE("density floor: the EOS gives p_cut at the floor density (rho0 for p_cut = 0)", "[sph][density_floor]") {
    solver::MaterialParams m = water();
    CHECK(solver::density_floor::of(m) == m.rho0);
    m.p_cut = -0.5 * m.bulkModulus();
    const double floor = solver::density_floor::of(m);
    CHECK(floor < m.rho0);
    CHECK(solver::murnaghan::pressure(floor, m) == Approx(m.p_cut).epsilon(1e-12));
    CHECK(solver::murnaghan::pressure(0.99 * floor, m) == m.p_cut);  // below it p carries no information
    m.p_cut = -2.0 * m.bulkModulus();  // beyond -k0 the EOS never reaches it: no floor
    CHECK(solver::density_floor::of(m) == 0.0);
    CHECK(solver::density_floor::apply(400.0, 1000.0) == 1000.0);
    CHECK(solver::density_floor::apply(1010.0, 1000.0) == 1010.0);
}

TEST_CASE("density floor: separating particles follow the plain continuity scheme either way",
          "[sph][density_floor]") {
    const Expansion plain = expand(false), floored = expand(true);
    // The final (isolated) density is the initial one minus the initial neighbour sum, for
    // every particle (identity of the continuity equation; the step's right-point rule makes
    // a small error): far below rho0, with or without the floor (it acts in the pair terms;
    // only the step differs, by the sound speed taken at the floor).
    for (const Expansion* e : {&plain, &floored}) {
        double worst = 0, lowest = 1e300;
        for (const auto& [id, rho] : e->final) {
            worst = std::max(worst, std::abs(rho - e->predicted.at(id)) / e->rho0.at(id));
            lowest = std::min(lowest, rho);
        }
        std::cout << "density floor " << (e == &plain ? "off" : "on") << " (125 separating particles): final rho "
                  << lowest << " kg/m3 at least (rho0 1000), |rho - (rho(0) - sum_j m W_ij(0))| / rho0 <= " << worst
                  << "\n";
        CHECK(worst < 0.02);
        CHECK(lowest < 400.0);  // an interior particle keeps only ~m W(0) = 0.16 rho0 here
    }
    CHECK(floored.massAfter == floored.massBefore);
    CHECK(plain.massAfter == plain.massBefore);

    // The outputs' volumes (flow depth, deposits, snapshots): with the floor every separated
    // particle counts as the liquid it is, m / rho_cut = m / rho0 here (p_cut = 0), so the
    // block keeps its liquid volume; m / rho would count the gaps between the particles as
    // slurry (the 4,410 m flow depth of the Yohutagawa map).
    const double liquid = floored.massAfter / water().rho0;
    std::cout << "density floor: volume of the separated block " << floored.volumeAfter << " m3 with the floor, "
              << plain.volumeAfter << " m3 as m / rho (liquid " << liquid << " m3)\n";
    CHECK(floored.volumeAfter == Approx(liquid).epsilon(1e-12));
    CHECK(plain.volumeAfter > 2.0 * liquid);
}

namespace {
// Two MEPH particles at rest 1 m apart along x, both with the deviatoric stress s; the
// second at density rho2. Returns the accelerations of the rate evaluation at t = 0.
std::pair<Vec3, Vec3> stressPair(double rho2, bool floor) {
    const solver::SolverConfig c = gravityFree(1.0, floor);
    solver::MaterialParams m;
    m.model = solver::MaterialModel::ElasticPlasticHydro;
    m.rho0 = 1650.0;
    m.c0 = 300.0;
    m.shear_modulus = 6e6;
    m.yield_stress = 4e4;
    solver::Solver s(c, {m});
    auto& P = s.particles();
    P.add(Vec3(0, 0, 0), Vec3::Zero(), 1650.0, 1650.0, 0);
    P.add(Vec3(1, 0, 0), Vec3::Zero(), 1650.0, rho2, 0);
    for (auto& si : P.s) si = solver::Sym3{2e4, -1e4, -1e4, 0, 0, 0};  // Pa, below the yield stress
    s.initialize();
    return P.id[0] == 0 ? std::pair{P.a[0], P.a[1]} : std::pair{P.a[1], P.a[0]};
}
}  // namespace

TEST_CASE("density floor: a thinned particle pushes with its stress at rho_cut, not 1/rho^2 times it",
          "[sph][density_floor]") {
    const double thin = 0.03 * 1650.0;  // the Yohutagawa splash
    const auto [r1, r2] = stressPair(1650.0, true);
    const auto [f1, f2] = stressPair(thin, true);
    const auto [o1, o2] = stressPair(thin, false);
    std::cout << "density floor (stress pair): |a| at rho0 " << r1.norm() << " m/s2; partner at 0.03 rho0: "
              << f1.norm() << " with the floor, " << o1.norm() << " without\n";
    REQUIRE(r1.norm() > 0.0);
    CHECK(f1 == r1);  // p = 0 at both densities, the pair terms see rho0
    CHECK(f2 == r2);
    CHECK(o1.norm() > 500.0 * r1.norm());  // ~ (1/0.03)^2 / 2 from s_2 / rho_2^2
    // Momentum is conserved in both (equal masses: a1 = -a2).
    CHECK((f1 + f2).norm() <= 1e-12 * f1.norm());
    CHECK((o1 + o2).norm() <= 1e-12 * o1.norm());
}
