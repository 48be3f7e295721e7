#pragma once
// Helpers that seed particles: a regular lattice filling a box, and a hydrostatic
// initial density so a column starts in equilibrium instead of ringing.
#include "solver/core/Material.hpp"
#include "solver/core/Particles.hpp"

namespace sabo::solver {

// Fills [lo, hi] with a cubic (dim 3) or square (dim 2, x-z at y = 0) lattice of spacing
// L0, particle centres L0/2 inside the faces; mass rho0 L0^dim (2D: per metre of depth),
// density rho0, at rest. Returns the number of particles added.
std::size_t fillBox(Particles& p, const Vec3& lo, const Vec3& hi, double L0, int dim, int materialIndex,
                    const MaterialParams& material);

// Sets rho (and so the EOS pressure) of the particles of `materialIndex` to the
// hydrostatic state p = rho0 |g| (zSurface - z), g along -z.
void setHydrostatic(Particles& p, int materialIndex, const MaterialParams& material, double zSurface, double g);

}  // namespace sabo::solver
