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

// x: the fluid positions; walls.planes(a, planes) writes the wall planes near fluid particle a
// (within 2 h_c) and returns how many, walls.imageSets(a, masks) the plane sets the fluid's own
// images use (Solver::wallPlanes, wallImageSets); grainGrid: built on grains.x.
template <int maxPlanes, int maxSets, class Walls>
void fluidFraction(const std::vector<Vec3>& x, const Walls& walls, const dem::Grains& grains, const CellGrid& grainGrid,
                   const Kernel& kernel, double epsMin, std::vector<double>& eps) {
    eps.resize(x.size());
    const double support = kernel.support();
    dem::forEachGrain(x.size(), [&](std::size_t a) {  // over fluid particles: the same dynamic chunks
        double solid = 0.0;
        const Vec3 xa = x[a];
        auto add = [&](const Vec3& at, const mirror_wall::Plane* planes, unsigned mask) {
            grainGrid.forEachNear(grains.x, at, support, [&](std::uint32_t k, const Vec3&, double r2) {
                double r = std::sqrt(r2);
                if (mask) {  // the image of grain k across the planes of mask, if k is in front of them all
                    Vec3 xkImage, shift;
                    if (!mirror_wall::image(planes, mask, xa - grains.x[k], xkImage, shift)) return;
                    r = xkImage.norm();
                    if (!(r < support)) return;
                }
                solid = mulAdd(dem::sphereVolume(grains.radius[k]), kernel.W(r), solid);
            });
        };
        add(xa, nullptr, 0u);
        mirror_wall::Plane planes[maxPlanes];
        unsigned masks[maxSets];
        walls.planes(a, planes);
        const int sets = walls.imageSets(a, masks);
        for (int s = 0; s < sets; ++s) {
            Vec3 mirrored = xa;  // x_a reflected across the planes of the set: |x_a - x_k'| = |mirrored - x_k|
            for (int p = 0; (masks[s] >> p) != 0u; ++p)
                if ((masks[s] >> p) & 1u) mirrored -= (2.0 * planes[p].d) * planes[p].n;
            add(mirrored, planes, masks[s]);
        }
        eps[a] = std::min(1.0, std::max(epsMin, 1.0 - solid));
    });
}

}  // namespace sabo::solver::coupling
