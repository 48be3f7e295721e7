// Seeding SPH slurry in the source zone and DEM grains in the sediment zone: volumes
// against the targets, nothing inside the terrain, no grain overlaps, and the real case.
#include "pipeline/simulate/seeding/SedimentBed.hpp"
#include "pipeline/simulate/seeding/SourceFill.hpp"
#include "core/Error.hpp"

#include "SyntheticDem.hpp"
#include "YohutagawaData.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <iostream>
#include <map>

using namespace sabo;
using namespace sabo::seeding;

namespace {

constexpr double X0 = 552000, Y0 = 3141000;
constexpr double kGx = 0.2, kGy = -0.1;  // plane gradient
double plane(double x, double y) { return 100 + kGx * (x - X0) + kGy * (y - Y0); }

Heightfield planeDem() { return test::functionDem(X0, Y0 + 100, 1, 100, plane); }

const std::vector<Ring> kSquare = {{{X0 + 20, Y0 + 20}, {X0 + 60, Y0 + 20}, {X0 + 60, Y0 + 60}, {X0 + 20, Y0 + 60}}};

// Normal distance from a point to the plane z = plane(x, y).
double aboveTilted(const std::array<double, 3>& p) {
    return (p[2] - plane(p[0], p[1])) / std::sqrt(1 + kGx * kGx + kGy * kGy);
}

}  // namespace

TEST_CASE("the level rule ponds the source volume lowest first, clear of a tilted ground", "[seeding][source]") {
    const Heightfield dem = planeDem();
    const double L0 = 0.8, V = 4000;
    const SourceFill f = fillSource(dem, kSquare, V, L0, FillRule::Level, "source");
    std::cout << "level fill: " << f.positions.size() << " particles, " << f.volume << " m3 of " << V
              << ", level " << f.level << " m\n";
    CHECK(f.volume == Approx(V).epsilon(0.01));
    CHECK(std::abs(f.volume - V) <= 0.5 * L0 * L0 * L0 + 1e-9);  // the nearest whole count
    double minClear = 1e300, maxTop = -1e300;
    for (const auto& p : f.positions) {
        minClear = std::min(minClear, aboveTilted(p));
        maxTop = std::max(maxTop, p[2] + 0.5 * L0);
    }
    CHECK(minClear >= 0.5 * L0 - 1e-5);  // the DEM is Float32: ~1e-5 m at 100 m
    CHECK(maxTop == Approx(f.level).margin(1e-9));
    // Ponding: no empty site is lower than a filled one, so every column reaches the level
    // to within one spacing (or is dry because its ground lies above it).
    std::map<std::pair<long, long>, double> top;
    for (const auto& p : f.positions) {
        auto key = std::make_pair(std::lround(std::floor(p[0] / L0)), std::lround(std::floor(p[1] / L0)));
        top[key] = std::max(top.count(key) ? top[key] : -1e300, p[2] + 0.5 * L0);
    }
    for (const auto& [key, t] : top) CHECK(t > f.level - L0 - 1e-9);
}

TEST_CASE("the layer rule spreads the source volume as a uniform layer", "[seeding][source]") {
    const Heightfield dem = planeDem();
    const double L0 = 0.8, V = 3000;
    const SourceFill f = fillSource(dem, kSquare, V, L0, FillRule::Layer, "source");
    CHECK(f.volume == Approx(V).epsilon(0.01));
    std::map<std::pair<long, long>, int> count;
    for (const auto& p : f.positions) ++count[{std::lround(std::floor(p[0] / L0)), std::lround(std::floor(p[1] / L0))}];
    int lo = 1 << 30, hi = 0;
    for (const auto& [k, n] : count) lo = std::min(lo, n), hi = std::max(hi, n);
    CHECK(hi - lo <= 1);  // a uniform layer with an evenly spread partial top layer
    CHECK(f.meanDepth == Approx(f.volume / f.planArea));
    for (const auto& p : f.positions) CHECK(aboveTilted(p) >= 0.5 * L0 - 1e-5);
}

TEST_CASE("source seeding rejects zones without columns and bad values", "[seeding][source][bad-input]") {
    const Heightfield dem = planeDem();
    const std::vector<Ring> off = {{{X0 + 200, Y0 + 200}, {X0 + 210, Y0 + 200}, {X0 + 210, Y0 + 210}}};
    CHECK_THROWS_WITH(fillSource(dem, off, 100, 0.8, FillRule::Level, "zones.geojson: feature 'source'"),
                      Catch::Contains("feature 'source'") && Catch::Contains("no lattice column"));
    CHECK_THROWS_AS(fillSource(dem, kSquare, -5, 0.8, FillRule::Level, "source"), InputError);
    CHECK_THROWS_WITH(fillRuleFromString("pond", "case.toml: seeding.source_fill"), Catch::Contains("'pond'"));
}

TEST_CASE("sediment grains hold the solid volume in the lowered bed without overlaps", "[seeding][sediment]") {
    const Heightfield dem = planeDem();
    SedimentParams p;
    p.solidVolume = 900;
    p.porosity = 0.6;
    p.spacing = 1.5;
    // The bed the solver sees: the plane lowered by d, as an exact signed distance.
    const double d0 = sedimentThickness(dem, kSquare, p, "transfer");
    const BedDistance lowered = [&](const std::array<double, 3>& c, double) {
        return aboveTilted({c[0], c[1], c[2] + d0});
    };
    const SedimentBed b = seedSediment(dem, kSquare, p, "transfer", lowered);
    std::cout << "sediment: " << b.centres.size() << " grains, thickness " << b.thickness << " m, solid "
              << b.solidVolume << " m3 of " << p.solidVolume << ", max lift " << b.maxLift << " m\n";
    CHECK(b.solidVolume == Approx(p.solidVolume).epsilon(1e-9));
    CHECK(b.thickness == Approx(p.solidVolume / 0.4 / b.planArea));
    // Clear of the lowered plane (its normal distance), and of each other (brute force).
    const double d = b.thickness;
    for (std::size_t i = 0; i < b.centres.size(); ++i) {
        const auto& c = b.centres[i];
        CHECK(aboveTilted({c[0], c[1], c[2] + d}) >= b.radii[i] * (1 - 1e-6));
    }
    CHECK(b.maxLift > 0);  // on this slope the nominal layer centre is too close to the bed
    std::size_t overlaps = 0;
    for (std::size_t i = 0; i < b.centres.size(); ++i)
        for (std::size_t j = i + 1; j < b.centres.size(); ++j) {
            const auto &a = b.centres[i], &c = b.centres[j];
            overlaps += std::hypot(a[0] - c[0], a[1] - c[1], a[2] - c[2]) < b.radii[i] + b.radii[j];
        }
    CHECK(overlaps == 0);
    // Below the original ground on the whole (the space the lowering made).
    double meanTopGap = 0;
    for (std::size_t i = 0; i < b.centres.size(); ++i)
        meanTopGap += plane(b.centres[i][0], b.centres[i][1]) - (b.centres[i][2] + b.radii[i]);
    CHECK(meanTopGap / b.centres.size() > -0.5 * p.spacing);
}

TEST_CASE("sediment seeding explains grains that cannot fit", "[seeding][sediment][bad-input]") {
    const Heightfield dem = planeDem();
    SedimentParams p;
    p.solidVolume = 9000;
    p.porosity = 0.1;  // 90% solid in layers about a spacing thick: no sphere lattice holds it
    CHECK_THROWS_WITH(seedSediment(dem, kSquare, p, "zones.geojson: feature 'transfer'"),
                      Catch::Contains("feature 'transfer'") && Catch::Contains("do not fit"));
    p.porosity = 1.2;
    CHECK_THROWS_WITH(seedSediment(dem, kSquare, p, "transfer"), Catch::Contains("porosity"));
}

TEST_CASE("Yohutagawa: the source and transfer zones seed the study's particle counts", "[seeding][yohutagawa]") {
    const Heightfield dem = test::yohutagawaDem(1.0);
    const ZoneSet zones = test::yohutagawaZones(dem);
    const Zone& source = *zones.find("source");
    const SourceFill f = fillSource(dem, source.rings, source.number("volume_m3"), 0.8, FillRule::Level, "source");
    std::cout << "Yohutagawa source: " << f.positions.size() << " SPH particles at 0.8 m, " << f.volume
              << " m3, level " << f.level << " m, mean depth " << f.meanDepth << " m\n";
    CHECK(f.volume == Approx(5800).epsilon(0.01));
    // docs/yohutagawa.md: about 11,300 particles for 5,800 m3 (5800 / 0.8^3 = 11,328).
    CHECK(f.positions.size() == Approx(11300).epsilon(0.01));

    const Zone& transfer = *zones.find("transfer");
    SedimentParams p;
    p.solidVolume = transfer.number("solid_volume_m3");
    p.porosity = transfer.number("porosity");
    p.spacing = 1.5;
    const SedimentBed b = seedSediment(dem, transfer.rings, p, "transfer");
    std::cout << "Yohutagawa transfer: " << b.centres.size() << " grains at 1.5 m, thickness " << b.thickness
              << " m over " << b.planArea << " m2, solid " << b.solidVolume << " m3, max lift " << b.maxLift
              << " m (study: 1,550 grains at 1-2 m)\n";
    CHECK(b.solidVolume == Approx(2800).epsilon(0.02));
    // Against the DEM lowered by d, sampled independently on a fine grid under each grain.
    double worst = 0;
    for (std::size_t i = 0; i < b.centres.size(); ++i) {
        const auto& c = b.centres[i];
        const double r = b.radii[i];
        for (double dx = -r; dx <= r; dx += r / 10)
            for (double dy = -r; dy <= r; dy += r / 10) {
                const double rho2 = dx * dx + dy * dy;
                if (rho2 > r * r) continue;
                const auto g = dem.ground(c[0] + dx, c[1] + dy);
                if (g) worst = std::max(worst, (*g - b.thickness) - (c[2] - std::sqrt(r * r - rho2)));
            }
    }
    std::cout << "Yohutagawa transfer: deepest grain overlap with the lowered DEM " << worst << " m\n";
    CHECK(worst < 0.02 * 0.7);  // 2% of a grain radius
}
