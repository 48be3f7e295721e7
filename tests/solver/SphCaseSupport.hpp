#pragma once
// Shared pieces of the SPH tests: conservation sums and dam-break setups built in C++
// (column a x n2 a against the left wall of an open box, 2D and 3D). The validation tests
// run case files instead (tests/pipeline/test_v2_dambreak.cpp).
#include <algorithm>
#include <cmath>
#include <vector>

#include "TestSupport.hpp"
#include "solver/Solver.hpp"
#include "solver/core/HydrostaticStart.hpp"
#include "solver/core/ParticleFill.hpp"

namespace sabo::test {

using solver::Vec3;

inline Vec3 totalMomentum(const solver::Particles& p) {
    Vec3 s = Vec3::Zero();
    for (std::size_t i = 0; i < p.size(); ++i) s += p.m[i] * p.v[i];
    return s;
}
inline double totalMass(const solver::Particles& p) {
    double s = 0;
    for (double m : p.m) s += m;
    return s;
}
inline double kineticEnergy(const solver::Particles& p) {
    double s = 0;
    for (std::size_t i = 0; i < p.size(); ++i) s += 0.5 * p.m[i] * p.v[i].squaredNorm();
    return s;
}

// 2D dam break: water column of width a and height n2*a at x in [0, a], box [0, length].
struct DamBreak2D {
    double a, L0, c0;
    solver::Solver solver;

    static solver::SolverConfig config(double L0, bool noSlip, double alpha) {
        solver::SolverConfig c;
        c.dim = 2;
        c.particle_spacing = L0;
        c.h_over_L0 = 1.3;
        c.av_alpha = alpha;
        c.contact.basal.law = noSlip ? solver::BasalLawKind::NoSlip : solver::BasalLawKind::FreeSlip;
        return c;
    }
    static solver::MaterialParams water(double c0) {
        solver::MaterialParams m;
        m.c0 = c0;
        return m;
    }
    // c0Factor: sound speed as a multiple of the velocity scale sqrt(2 g H).
    DamBreak2D(double a_, double n2, double length, int cellsAcross, double c0Factor, bool noSlip = true,
               double alpha = 0.02)
        : a(a_), L0(a_ / cellsAcross), c0(c0Factor * std::sqrt(2.0 * 9.81 * n2 * a_)),
          solver(config(a_ / cellsAcross, noSlip, alpha), {water(c0Factor * std::sqrt(2.0 * 9.81 * n2 * a_))}) {
        solver::fillBox(solver.particles(), {0, 0, 0}, {a, 0, n2 * a}, L0, 2, 0, solver.materials()[0]);
        solver::setHydrostatic(solver.particles(), 0, solver.particles().size(), solver.materials()[0], 9.81,
                               solver::Vec3::UnitZ(), n2 * a);
        solver.addWalls(solver::openBox({0, -L0, 0}, {length, L0, 2.0 * n2 * a}, 2), "tank");
        solver.initialize();
    }
    // Surge front: the furthest particle's edge (centre + L0/2), over a.
    double front() const {
        double xmax = 0;
        for (const Vec3& x : solver.particles().x) xmax = std::max(xmax, x.x());
        return (xmax + 0.5 * L0) / a;
    }
    double timeScale() const { return std::sqrt(2.0 * 9.81 / a); }  // T = t * timeScale
};

// 3D dam break: column a (x) by width (y) by n2*a (z) against the x- wall of an open tank
// [0, length] x [0, width]; all walls share the slip setting.
struct DamBreak3D {
    double a, L0;
    solver::Solver solver;

    static solver::SolverConfig config(double L0, bool noSlip, double alpha) {
        solver::SolverConfig c = DamBreak2D::config(L0, noSlip, alpha);
        c.dim = 3;
        return c;
    }
    DamBreak3D(double a_, double n2, double length, double width, int cellsAcross, double c0Factor, bool noSlip,
               double alpha)
        : a(a_), L0(a_ / cellsAcross),
          solver(config(a_ / cellsAcross, noSlip, alpha), {DamBreak2D::water(c0Factor * std::sqrt(2.0 * 9.81 * n2 * a_))}) {
        solver::fillBox(solver.particles(), {0, 0, 0}, {a, width, n2 * a}, L0, 3, 0, solver.materials()[0]);
        solver::setHydrostatic(solver.particles(), 0, solver.particles().size(), solver.materials()[0], 9.81,
                               solver::Vec3::UnitZ(), n2 * a);
        solver.addWalls(solver::openBox({0, 0, 0}, {length, width, 2.0 * n2 * a}, 3), "tank");
        solver.initialize();
    }
    double front() const {
        double xmax = 0;
        for (const Vec3& x : solver.particles().x) xmax = std::max(xmax, x.x());
        return (xmax + 0.5 * L0) / a;
    }
    double timeScale() const { return std::sqrt(2.0 * 9.81 / a); }
};

}  // namespace sabo::test
