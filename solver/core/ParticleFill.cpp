#include "solver/core/ParticleFill.hpp"

#include <algorithm>
#include <cmath>

namespace sabo::solver {

std::size_t fillBox(Particles& p, const Vec3& lo, const Vec3& hi, double L0, int dim, int materialIndex,
                    const MaterialParams& material) {
    auto count = [&](double a, double b) { return std::max<long>(0, std::lround((b - a) / L0)); };
    const long nx = count(lo.x(), hi.x()), nz = count(lo.z(), hi.z());
    const long ny = dim == 2 ? 1 : count(lo.y(), hi.y());
    const double mass = material.rho0 * std::pow(L0, dim);
    const std::size_t before = p.size();
    p.reserve(before + std::size_t(nx * ny * nz));
    for (long k = 0; k < nz; ++k)
        for (long j = 0; j < ny; ++j)
            for (long i = 0; i < nx; ++i) {
                const double y = dim == 2 ? 0.0 : lo.y() + (double(j) + 0.5) * L0;
                p.add({lo.x() + (double(i) + 0.5) * L0, y, lo.z() + (double(k) + 0.5) * L0}, Vec3::Zero(), mass,
                      material.rho0, materialIndex);
            }
    return p.size() - before;
}

}  // namespace sabo::solver
