#pragma once
// Every field of Particles with its I/O name, listed once, so checkpoints cannot forget
// one. tests/solver/test_io.cpp fails when Particles gains a field this list lacks.
#include <type_traits>

#include "solver/core/Particles.hpp"

namespace sabo::solver::io {

constexpr int kParticleFieldCount = 14;

// Calls f(name, field) for each field (P = Particles or const Particles).
template <class P, class F>
void forEachParticleField(P& p, F&& f) {
    static_assert(std::is_same_v<std::remove_const_t<P>, Particles>);
    f("position", p.x);
    f("velocity", p.v);
    f("acceleration", p.a);
    f("contact_force", p.fc);
    f("density", p.rho);
    f("density_rate", p.drho);
    f("pressure", p.p);
    f("plastic_strain", p.epsp);
    f("mass", p.m);
    f("effective_viscosity", p.muEff);
    f("fluid_fraction", p.eps);
    f("deviatoric_stress", p.s);
    f("material", p.material);
    f("id", p.id);
}

// Number of scalar components per particle of a field element type.
template <class T>
constexpr int componentsOf() {
    if constexpr (std::is_same_v<T, Vec3>) return 3;
    else if constexpr (std::is_same_v<T, Sym3>) return 6;
    else return 1;
}
static_assert(sizeof(Vec3) == 3 * sizeof(double) && sizeof(Sym3) == 6 * sizeof(double),
              "Vec3 and Sym3 must be plain packed doubles to be written as n x k arrays");

}  // namespace sabo::solver::io
