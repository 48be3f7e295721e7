#pragma once
// Every field of dem::Grains with its I/O name, listed once, so checkpoints cannot forget
// one (as ParticleFields.hpp for the SPH particles; tests/solver/test_coupled.cpp checks
// the count against the struct's size).
#include <type_traits>

#include "solver/dem/Grains.hpp"

namespace sabo::solver::io {

constexpr int kGrainFieldCount = 13;

// Calls f(name, field) for each field (G = dem::Grains or const dem::Grains).
template <class G, class F>
void forEachGrainField(G& g, F&& f) {
    static_assert(std::is_same_v<std::remove_const_t<G>, dem::Grains>);
    f("position", g.x);
    f("velocity", g.v);
    f("angular_velocity", g.w);
    f("contact_force", g.f);
    f("contact_torque", g.torque);
    f("external_force", g.fExt);
    f("radius", g.radius);
    f("mass", g.m);
    f("inertia", g.inertia);
    f("material", g.material);
    f("contact_count", g.contacts);
    f("wall_contact_count", g.wallContacts);
    f("id", g.id);
}

}  // namespace sabo::solver::io
