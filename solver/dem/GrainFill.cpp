#include "solver/dem/GrainFill.hpp"

#include <cmath>
#include <random>

#include "solver/core/Validate.hpp"

namespace sabo::solver::dem {

std::size_t fillLattice(Grains& grains, const LatticeBlock& b, const std::string& where) {
    SABO_EXPECT(where, b.radiusMin > 0.0, b.radiusMin);
    SABO_EXPECT(where, b.radiusMax >= b.radiusMin, b.radiusMax);
    SABO_EXPECT(where, b.density > 0.0, b.density);
    SABO_EXPECT(where, b.jitter >= 0.0, b.jitter);
    SABO_EXPECT(where, b.spacing > 2.0 * (b.radiusMax + b.jitter), b.spacing);
    std::mt19937_64 rng(b.seed);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    const Vec3 ext = b.hi - b.lo;
    const int nx = int(std::floor(ext.x() / b.spacing)), ny = int(std::floor(ext.y() / b.spacing)),
              nz = int(std::floor(ext.z() / b.spacing));
    std::size_t added = 0;
    for (int k = 0; k < nz; ++k)
        for (int j = 0; j < ny; ++j)
            for (int i = 0; i < nx; ++i) {
                const Vec3 c = b.lo + b.spacing * Vec3(i + 0.5, j + 0.5, k + 0.5);
                const double r = b.radiusMin + (b.radiusMax - b.radiusMin) * unit(rng);
                const Vec3 d(unit(rng) - 0.5, unit(rng) - 0.5, unit(rng) - 0.5);
                grains.add(c + 2.0 * b.jitter * d, Vec3::Zero(), r, b.density, b.material);
                ++added;
            }
    return added;
}

}  // namespace sabo::solver::dem
