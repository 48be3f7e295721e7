#pragma once
// Seeds particles: a regular lattice filling a box (their hydrostatic initial density:
// HydrostaticStart.hpp).
#include "solver/core/Material.hpp"
#include "solver/core/Particles.hpp"

namespace sabo::solver {

// Fills [lo, hi] with a cubic (dim 3) or square (dim 2, x-z at y = 0) lattice of spacing
// L0, particle centres L0/2 inside the faces; mass rho0 L0^dim (2D: per metre of depth),
// density rho0, at rest. Returns the number of particles added.
std::size_t fillBox(Particles& p, const Vec3& lo, const Vec3& hi, double L0, int dim, int materialIndex,
                    const MaterialParams& material);

}  // namespace sabo::solver
