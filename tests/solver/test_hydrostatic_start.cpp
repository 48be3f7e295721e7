// The hydrostatic start (solver/core/HydrostaticStart.hpp, docs/physics.md 2): every particle's
// density must give, through the Murnaghan EOS, p = rho0 |g| depth below its free surface --
// one flat surface along a tilted `up` (a fluid block under tilted gravity), or one per
// lattice column (a seeded source zone) -- and nothing outside the given range changes.
#include <catch2/catch.hpp>

#include <cmath>
#include <map>

#include "solver/core/HydrostaticStart.hpp"
#include "solver/core/ParticleFill.hpp"
#include "solver/sph/Murnaghan.hpp"

using namespace sabo::solver;

namespace {
MaterialParams slurry() {
    MaterialParams m;
    m.rho0 = 1800.0;
    m.c0 = 30.0;
    m.gamma = 7.0;
    return m;
}
}  // namespace

TEST_CASE("hydrostatic start: p = rho0 g depth below one surface, along a tilted up", "[hydrostatic]") {
    const MaterialParams m = slurry();
    const double g = 9.81, L0 = 0.05, theta = 0.3;
    const Vec3 up(std::sin(theta), 0.0, std::cos(theta));
    Particles p;
    fillBox(p, {0, 0, 0}, {0.5, 0.2, 1.0}, L0, 3, 0, m);
    fillBox(p, {2, 0, 0}, {2.2, 0.2, 0.2}, L0, 3, 0, m);  // a second block, left alone
    const std::size_t first = 0, last = 10 * 4 * 20;
    double top = -1e9;
    for (std::size_t i = first; i < last; ++i) top = std::max(top, p.x[i].dot(up) + 0.5 * L0);
    setHydrostatic(p, first, last, m, g, up, top);
    for (std::size_t i = first; i < last; ++i) {
        const double depth = top - p.x[i].dot(up);
        REQUIRE(depth > 0.0);
        CHECK(murnaghan::pressure(p.rho[i], m) == Approx(m.rho0 * g * depth).epsilon(1e-9));
        CHECK(p.rho[i] > m.rho0);
    }
    for (std::size_t i = last; i < p.size(); ++i) CHECK(p.rho[i] == m.rho0);
}

TEST_CASE("hydrostatic start: a surface per column, and rho0 above it", "[hydrostatic]") {
    const MaterialParams m = slurry();
    const double g = 9.81, L0 = 0.1;
    Particles p;
    for (int c = 0; c < 3; ++c)  // columns of 1, 2 and 3 particles, their tops at different heights
        for (int k = 0; k <= c; ++k) p.add({c * L0, 0.0, (k + 0.5) * L0}, Vec3::Zero(), 1.0, m.rho0, 0);
    std::map<double, double> columnTop;
    for (const Vec3& x : p.x) columnTop[x.x()] = std::max(columnTop[x.x()], x.z() + 0.5 * L0);
    setHydrostatic(p, 0, p.size(), m, g, Vec3::UnitZ(), [&](std::size_t i) { return columnTop.at(p.x[i].x()); });
    for (std::size_t i = 0; i < p.size(); ++i) {
        const double depth = columnTop.at(p.x[i].x()) - p.x[i].z();
        CHECK(murnaghan::pressure(p.rho[i], m) == Approx(m.rho0 * g * depth).epsilon(1e-9));
    }
    CHECK(p.rho[0] == Approx(p.rho[2]).epsilon(1e-12));  // each column's top sits L0/2 below its surface
    CHECK(p.rho[0] == Approx(p.rho[5]).epsilon(1e-12));
    CHECK(p.rho[3] > p.rho[4]);

    setHydrostatic(p, 0, p.size(), m, g, Vec3::UnitZ(), 0.0);  // a surface below them all
    for (std::size_t i = 0; i < p.size(); ++i) CHECK(p.rho[i] == m.rho0);
}
