#include "pipeline/simulate/seeding/SedimentBed.hpp"

#include "pipeline/simulate/seeding/Columns.hpp"
#include "core/Error.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <random>

namespace sabo::seeding {

namespace {

void validate(const SedimentParams& p, const std::string& where) {
    auto bad = [&](const char* key, double v, const char* expected) {
        return InputError(fmt::format("{}: {} = {}: must be {}", where, key, v, expected));
    };
    if (!(p.solidVolume > 0)) throw bad("solid volume", p.solidVolume, "> 0 m3");
    if (!(p.porosity > 0 && p.porosity < 1)) throw bad("porosity", p.porosity, "in (0, 1)");
    if (!(p.spacing > 0)) throw bad("grain spacing", p.spacing, "> 0 m");
    if (!(p.radiusSpread >= 0 && p.radiusSpread < 0.5)) throw bad("radius spread", p.radiusSpread, "in [0, 0.5)");
}

std::vector<Column> columnsOf(const Heightfield& dem, const std::vector<Ring>& polygon, const SedimentParams& p,
                              const std::string& where) {
    validate(p, where);
    auto cols = latticeColumns(dem, polygon, p.spacing, 0);
    if (cols.empty())
        throw InputError(fmt::format("{}: no grain column of spacing {} m lies inside the zone on the terrain", where,
                                     p.spacing));
    return cols;
}

double thicknessOf(std::size_t columns, const SedimentParams& p) {
    return p.solidVolume / (1 - p.porosity) / (static_cast<double>(columns) * p.spacing * p.spacing);
}

// Bed = DEM lowered by d. The sphere clears it where its lowest point above each plan
// point q at distance rho stays above the bed: c_z - sqrt(r^2 - rho^2) >= bed(q),
// sampled at the centre and on 4 rings of 12 points (on a plane the contact lies at
// rho = r sin(slope), so the rings bracket it; the result is within ~1% of r).
BedDistance loweredDem(const Heightfield& dem, double d) {
    return [&dem, d](const std::array<double, 3>& c, double r) {
        double clear = 1e300;
        auto check = [&](double rho, double a) {
            const auto g = dem.ground(c[0] + rho * std::cos(a), c[1] + rho * std::sin(a));
            if (g) clear = std::min(clear, c[2] - (*g - d) - std::sqrt(std::max(0.0, r * r - rho * rho)) + r);
        };
        check(0, 0);
        for (int ring = 1; ring <= 4; ++ring)
            for (int k = 0; k < 12; ++k) check(r * ring / 4.0, k * M_PI / 6);
        return clear;
    };
}

}  // namespace

double sedimentThickness(const Heightfield& dem, const std::vector<Ring>& polygon, const SedimentParams& params,
                         const std::string& where) {
    return thicknessOf(columnsOf(dem, polygon, params, where).size(), params);
}

SedimentBed seedSediment(const Heightfield& dem, const std::vector<Ring>& polygon, const SedimentParams& p,
                         const std::string& where, const BedDistance& bedDistance) {
    const auto cols = columnsOf(dem, polygon, p, where);
    SedimentBed out;
    out.planArea = static_cast<double>(cols.size()) * p.spacing * p.spacing;
    out.bulkVolume = p.solidVolume / (1 - p.porosity);
    out.thickness = out.bulkVolume / out.planArea;
    const int layers = std::max(1, static_cast<int>(std::lround(out.thickness / p.spacing)));
    const double dz = out.thickness / layers;
    const std::size_t n = cols.size() * static_cast<std::size_t>(layers);

    // Radii: the spread drawn first, then one scale for the exact solid volume.
    std::mt19937_64 rng(p.seed);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    std::vector<double> shape(n);
    double cubes = 0;
    for (double& s : shape) {
        s = 1 + p.radiusSpread * u(rng);
        cubes += s * s * s;
    }
    const double scale = std::cbrt(p.solidVolume / (4.0 / 3.0 * M_PI * cubes));
    const double rMax = scale * (1 + p.radiusSpread);
    if (2 * rMax > p.spacing)
        throw InputError(fmt::format(
            "{}: grains of radius up to {:.3f} m (for {} m3 of solid in {} grains) do not fit columns {} m apart; "
            "the lattice holds at most a solid fraction of pi/6 = 0.52 per layer: lower the radius spread, or "
            "check solid_volume_m3 and porosity (1 - n = {:.2f})",
            where, rMax, p.solidVolume, n, p.spacing, 1 - p.porosity));

    const BedDistance bed = bedDistance ? bedDistance : loweredDem(dem, out.thickness);
    std::size_t k = 0;
    for (const Column& c : cols) {
        double below = -1e300;  // top of the previous grain in the column
        for (int layer = 0; layer < layers; ++layer, ++k) {
            const double r = scale * shape[k];
            const double nominal = c.ground - out.thickness + (layer + 0.5) * dz;
            std::array<double, 3> centre{c.x, c.y, std::max(nominal, below + r)};
            // Lift until clear of the bed; the distance is exact for a mesh, so one or
            // two steps suffice (a bounded loop guards against a bed that keeps rising).
            for (int it = 0; it < 50; ++it) {
                const double clear = bed(centre, 2 * r);
                if (clear >= r * (1 - 1e-9)) break;
                centre[2] += r - clear + 1e-6;
            }
            out.maxLift = std::max(out.maxLift, centre[2] - nominal);
            below = centre[2] + r;
            out.maxTopAboveGround = std::max(out.maxTopAboveGround, below - c.ground);
            out.centres.push_back(centre);
            out.radii.push_back(r);
            out.solidVolume += 4.0 / 3.0 * M_PI * r * r * r;
        }
    }
    return out;
}

}  // namespace sabo::seeding
