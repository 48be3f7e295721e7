#include "solver/dem/GrainPacking.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <numeric>

#include "solver/core/Validate.hpp"
#include "solver/neighbors/CellGrid.hpp"
#include "core/Error.hpp"

namespace sabo::solver::dem {

void SizeDistribution::validate(const std::string& where) const {
    if (radii.empty()) {  // uniform in [radiusMin, radiusMax]
        SABO_EXPECT(where, radiusMin > 0.0, radiusMin);
        SABO_EXPECT(where, radiusMax >= radiusMin, radiusMax);
        return;
    }
    SABO_EXPECT(where, radii.size() == 1 || fractions.size() == radii.size(), double(fractions.size()));
    for (double r : radii) SABO_EXPECT(where, r > 0.0, r);
    if (radii.size() > 1) {
        double sum = 0.0;
        for (double f : fractions) {
            SABO_EXPECT(where, f >= 0.0, f);
            sum += f;
        }
        SABO_EXPECT(where, std::abs(sum - 1.0) <= 1e-6, sum);
    }
}

// Volume fractions f_i become number probabilities f_i / V_i (normalised).
double SizeDistribution::sample(std::mt19937_64& rng) const {
    const double u = std::uniform_real_distribution<double>(0.0, 1.0)(rng);
    if (radii.empty()) return radiusMin + (radiusMax - radiusMin) * u;
    if (radii.size() == 1) return radii[0];
    double total = 0.0;
    for (std::size_t i = 0; i < radii.size(); ++i) total += fractions[i] / sphereVolume(radii[i]);
    double acc = 0.0;
    for (std::size_t i = 0; i < radii.size(); ++i) {
        acc += fractions[i] / sphereVolume(radii[i]) / total;
        if (u < acc) return radii[i];
    }
    return radii.back();
}

double SizeDistribution::largest() const {
    return radii.empty() ? radiusMax : *std::max_element(radii.begin(), radii.end());
}

double SizeDistribution::meanVolume() const {
    if (radii.empty()) {  // E[4/3 pi r^3], r uniform on [a, b]: pi (b^4 - a^4) / (3 (b - a))
        const double a = radiusMin, b = radiusMax;
        return b > a ? std::numbers::pi * (b * b * b * b - a * a * a * a) / (3.0 * (b - a)) : sphereVolume(a);
    }
    if (radii.size() == 1) return sphereVolume(radii[0]);
    double count = 0.0;  // grains per unit solid volume
    for (std::size_t i = 0; i < radii.size(); ++i) count += fractions[i] / sphereVolume(radii[i]);
    return 1.0 / count;
}

namespace {

std::size_t fillLatticeAt(Grains& G, const PackedBlock& b, const std::string& where, std::mt19937_64& rng) {
    const double rMax = b.sizes.largest();
    const double spacing = std::cbrt(b.sizes.meanVolume() / (1.0 - b.porosity));
    if (spacing < 2.0 * rMax)
        throw InputError(fmt::format("{}: porosity {} is too low for a simple cubic lattice of these grains (spacing {:.4g} m "
                                     "< largest diameter {:.4g} m; least porosity {:.3f}); use packing = \"random\" or a "
                                     "higher porosity",
                                     where, b.porosity, spacing, 2.0 * rMax,
                                     1.0 - b.sizes.meanVolume() / std::pow(2.0 * rMax, 3)));
    const Vec3 ext = b.hi - b.lo;
    const int nx = int(std::floor(ext.x() / spacing)), ny = int(std::floor(ext.y() / spacing)),
              nz = int(std::floor(ext.z() / spacing));
    if (nx < 1 || ny < 1 || nz < 1)
        throw InputError(fmt::format("{}: the box is smaller than one lattice cell ({:.4g} m) in some direction", where,
                                     spacing));
    std::size_t added = 0;
    for (int k = 0; k < nz; ++k)
        for (int j = 0; j < ny; ++j)
            for (int i = 0; i < nx; ++i) {
                const Vec3 c = b.lo + spacing * Vec3(i + 0.5, j + 0.5, k + 0.5);
                G.add(c, b.velocity, b.sizes.sample(rng), b.density, b.material);
                ++added;
            }
    return added;
}

std::size_t fillRandom(Grains& G, const PackedBlock& b, const std::string& where, std::mt19937_64& rng) {
    const double rMax = b.sizes.largest();
    const Vec3 ext = b.hi - b.lo;
    for (int k = 0; k < 3; ++k)
        if (!(ext[k] > 2.0 * rMax))
            throw InputError(fmt::format("{}: the box is narrower than the largest grain diameter {:.4g} m in {}", where,
                                         2.0 * rMax, "xyz"[k]));
    const double target = (1.0 - b.porosity) * ext.prod();
    // Cell hash of the placed grains: a candidate tests the 27 cells of edge 2 r_max around it.
    const double cell = 2.0 * rMax;
    const int nx = std::max(1, int(ext.x() / cell)), ny = std::max(1, int(ext.y() / cell)),
              nz = std::max(1, int(ext.z() / cell));
    std::vector<std::vector<std::uint32_t>> cells(std::size_t(nx) * ny * nz);
    auto cellOf = [&](const Vec3& x, int k, int n) { return std::clamp(int((x[k] - b.lo[k]) / ext[k] * n), 0, n - 1); };
    std::vector<Vec3> placed;
    std::vector<double> radius;
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    double solid = 0.0;
    std::size_t failures = 0;
    const std::size_t maxFailures = 20000;  // consecutive misses before we call it jammed
    double r = b.sizes.sample(rng);
    while (solid < target) {
        const Vec3 x(b.lo.x() + r + (ext.x() - 2 * r) * unit(rng), b.lo.y() + r + (ext.y() - 2 * r) * unit(rng),
                     b.lo.z() + r + (ext.z() - 2 * r) * unit(rng));
        const int cx = cellOf(x, 0, nx), cy = cellOf(x, 1, ny), cz = cellOf(x, 2, nz);
        bool free = true;
        for (int kz = std::max(0, cz - 1); kz <= std::min(nz - 1, cz + 1) && free; ++kz)
            for (int ky = std::max(0, cy - 1); ky <= std::min(ny - 1, cy + 1) && free; ++ky)
                for (int kx = std::max(0, cx - 1); kx <= std::min(nx - 1, cx + 1) && free; ++kx)
                    for (std::uint32_t q : cells[(std::size_t(kz) * ny + ky) * nx + kx]) {
                        const double d = r + radius[q];
                        if ((placed[q] - x).squaredNorm() < d * d) {
                            free = false;
                            break;
                        }
                    }
        if (!free) {
            if (++failures > maxFailures)
                throw InputError(fmt::format(
                    "{}: random packing jammed at porosity {:.3f} before reaching {} (random sequential addition "
                    "stops near 0.62 for equal spheres); use a higher porosity, or packing = \"lattice\"",
                    where, 1.0 - solid / ext.prod(), b.porosity));
            continue;
        }
        failures = 0;
        cells[(std::size_t(cz) * ny + cy) * nx + cx].push_back(std::uint32_t(placed.size()));
        placed.push_back(x);
        radius.push_back(r);
        solid += sphereVolume(r);
        r = b.sizes.sample(rng);
    }
    for (std::size_t q = 0; q < placed.size(); ++q) G.add(placed[q], b.velocity, radius[q], b.density, b.material);
    return placed.size();
}

}  // namespace

std::size_t fillPacked(Grains& grains, const PackedBlock& b, const std::string& where) {
    b.sizes.validate(where);
    SABO_EXPECT(where, b.porosity > 0.0 && b.porosity < 1.0, b.porosity);
    std::mt19937_64 rng(b.seed);
    // Ids continue the running index (Grains::add), so blocks appended later keep them unique.
    return b.packing == Packing::Lattice ? fillLatticeAt(grains, b, where, rng) : fillRandom(grains, b, where, rng);
}

}  // namespace sabo::solver::dem
