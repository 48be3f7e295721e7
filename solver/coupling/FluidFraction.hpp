#pragma once
// Fluid volume fraction at each SPH particle, for the locally averaged coupling
// (docs/physics.md 4b; Anderson & Jackson 1967, Ind. Eng. Chem. Fund. 6:527; in SPH-DEM
// Robinson, Ramaioli & Luding 2014, Int. J. Multiphase Flow 59:121):
//   eps_a = 1 - sum_k V_k W(x_a - x_k, h_c),   clipped to [eps_min, 1],
// V_k = pi d_k^3 / 6 the grain volumes, W the coupling kernel. The fluid's density rho_a is
// then the apparent density eps_a rho_f (continuity carries it) and the EOS reads
// rho_a / eps_a (Solver::updatePressure).
// Walls (our addition): the sum also runs over the grains' mirror images behind the wall
// planes near x_a (each plane, and mutually orthogonal sets of them, as the fluid's own
// images: MirrorWall.hpp). Without them a kernel cut by a wall misses the solid behind it,
// which is none: a suspension next to a wall looked a third lighter there than inside
// (eps 0.8 against 0.66 at a wall of V11's tank), and the light rim rose along the walls
// while the core sank, at 30 times the settling speed.
// Gather-style: each fluid particle sums its grains in the grain grid's order, the same for
// any thread count.
#include <cmath>
#include <vector>

#include "solver/core/Kernel.hpp"
#include "solver/core/MulAdd.hpp"
#include "solver/dem/GrainLoop.hpp"
#include "solver/dem/Grains.hpp"
#include "solver/neighbors/CellGrid.hpp"
#include "solver/walls/MirrorWall.hpp"

namespace sabo::solver::coupling {

// x: the fluid positions; planesOf(a, planes) writes the wall planes near fluid particle a
// (at most maxPlanes, within 2 h_c) and returns how many; grainGrid: built on grains.x.
template <int maxPlanes, class PlanesOf>
void fluidFraction(const std::vector<Vec3>& x, PlanesOf&& planesOf, const dem::Grains& grains,
                   const CellGrid& grainGrid, const Kernel& kernel, double epsMin, std::vector<double>& eps) {
    eps.resize(x.size());
    const double support = kernel.support();
    dem::forEachGrain(x.size(), [&](std::size_t a) {  // over fluid particles: the same dynamic chunks
        double solid = 0.0;
        const Vec3 xa = x[a];
        grainGrid.forEachNear(grains.x, xa, support, [&](std::uint32_t k, const Vec3&, double r2) {
            solid = mulAdd(dem::sphereVolume(grains.radius[k]), kernel.W(std::sqrt(r2)), solid);
        });
        mirror_wall::Plane planes[maxPlanes];
        const int count = planesOf(a, planes);
        for (unsigned mask = 1; mask < (1u << count); ++mask) {
            bool orthogonal = true;
            Vec3 mirrored = xa;  // x_a reflected across the planes of mask: |x_a - x_k'| = |mirrored - x_k|
            for (int p = 0; p < count && orthogonal; ++p) {
                if (!((mask >> p) & 1u)) continue;
                for (int q = p + 1; q < count && orthogonal; ++q)
                    if ((mask >> q) & 1u)
                        orthogonal = std::abs(planes[p].n.dot(planes[q].n)) < mirror_wall::orthogonalTolerance;
                mirrored -= (2.0 * planes[p].d) * planes[p].n;
            }
            if (!orthogonal) continue;
            grainGrid.forEachNear(grains.x, mirrored, support, [&](std::uint32_t k, const Vec3&, double) {
                Vec3 xkImage, shift;  // the image of grain k, if k is in front of every plane of mask
                if (!mirror_wall::image(planes, mask, xa - grains.x[k], xkImage, shift)) return;
                const double r = xkImage.norm();
                if (r < support) solid = mulAdd(dem::sphereVolume(grains.radius[k]), kernel.W(r), solid);
            });
        }
        eps[a] = std::min(1.0, std::max(epsMin, 1.0 - solid));
    });
}

}  // namespace sabo::solver::coupling
