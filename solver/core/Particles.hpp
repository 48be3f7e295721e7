#pragma once
// Particle state as structure-of-arrays (one std::vector per field), the layout the
// pair loops stream through. Fields, units:
//   x position m, v velocity m/s, a acceleration m/s^2 (last evaluated rate, kept for
//   the first half-kick of the next step and in checkpoints), rho density kg/m^3,
//   drho density rate kg/m^3/s, p pressure Pa, s deviatoric stress Pa (symmetric,
//   6 components), epsp accumulated effective plastic strain, m mass kg, material index
//   into the run's material list, id a stable particle id (survives reordering),
//   fc wall-contact force on the particle N (last rate evaluation), muEff the effective
//   viscosity of the last stress update Pa s (enters the viscous step limit), eps the fluid
//   volume fraction around the particle (1; below 1 among grains with the locally averaged
//   coupling, docs/physics.md 4b: rho is then the apparent density eps rho_f).
#include <cstdint>
#include <vector>

#include "solver/core/Vec3.hpp"

namespace sabo::solver {

struct Particles {
    std::vector<Vec3> x, v, a, fc;
    std::vector<double> rho, drho, p, epsp, m, muEff, eps;
    std::vector<Sym3> s;
    std::vector<std::int32_t> material;
    std::vector<std::int64_t> id;

    std::size_t size() const { return x.size(); }
    void reserve(std::size_t n);
    // Appends a particle at rest-state rates; id defaults to the running index.
    void add(const Vec3& pos, const Vec3& vel, double mass, double density, int materialIndex);
    // Reorders every field so that new index k holds old particle order[k]. order may also
    // be a selection (fewer indices: the others are dropped, e.g. the outflow, Solver.cpp).
    // Uses the internal scratch buffers: no allocation once they have grown.
    void permute(const std::vector<std::uint32_t>& order);

private:
    std::vector<Vec3> scratchVec_;
    std::vector<double> scratchReal_;
    std::vector<Sym3> scratchSym_;
    std::vector<std::int64_t> scratchInt_;
};

// m_i / rho_i of every particle, m^3: the volume at the densities `rho` (one per particle:
// p.rho, or the solver's pair densities with the density floor, Solver::particleVolumes).
inline std::vector<double> volumesAt(const Particles& p, const std::vector<double>& rho) {
    std::vector<double> v(p.size());
    for (std::size_t i = 0; i < v.size(); ++i) v[i] = p.m[i] / rho[i];
    return v;
}

}  // namespace sabo::solver
