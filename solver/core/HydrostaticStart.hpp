#pragma once
// Hydrostatic start (docs/physics.md 2): a particle at depth d below the free surface starts at
// the density whose equation-of-state pressure is the hydrostatic one,
//   p = rho0 |g| d,   rho = rho0 (1 + p / k0)^(1/gamma)   (Murnaghan inverted, Murnaghan.hpp),
// so a column starts in equilibrium instead of ringing. The one initial density the
// pipeline's fluid blocks and seeded source zones and the tests' columns all use.
#include <algorithm>
#include <concepts>
#include <cstddef>

#include "solver/core/Material.hpp"
#include "solver/core/Particles.hpp"
#include "solver/sph/Murnaghan.hpp"

namespace sabo::solver {

// Sets rho of the particles [first, last) from their depth below the free surface:
// depth = surfaceAt(i) - x_i . up (m; 0 above the surface), with `up` the unit vector against
// gravity and g = |g| (m/s^2). surfaceAt(i): the surface's height along `up` over particle
// i (a lattice column's top, say).
template <std::invocable<std::size_t> SurfaceAt>
void setHydrostatic(Particles& p, std::size_t first, std::size_t last, const MaterialParams& material, double g,
                    const Vec3& up, SurfaceAt&& surfaceAt) {
    for (std::size_t i = first; i < last; ++i) {
        const double depth = std::max(0.0, surfaceAt(i) - p.x[i].dot(up));
        p.rho[i] = murnaghan::density(material.rho0 * g * depth, material);
    }
}

// The same below one flat free surface at height `surface` along `up` (a block's top).
inline void setHydrostatic(Particles& p, std::size_t first, std::size_t last, const MaterialParams& material,
                           double g, const Vec3& up, double surface) {
    setHydrostatic(p, first, last, material, g, up, [surface](std::size_t) { return surface; });
}

}  // namespace sabo::solver
