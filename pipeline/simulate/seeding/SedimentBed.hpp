#pragma once
// Seeding a sediment zone with DEM grains (issue 5; docs/yohutagawa.md: 1,550 spheres at
// 1-2 m spacing, 2,800 m3 of solid at porosity 0.6). The sediment is part of the channel:
// the terrain under the zone is lowered by the thickness d that holds the zone's bulk
// volume Vs / (1 - n) over its plan area, and that space is filled with grains:
//  - columns on a square lattice of `spacing` over the polygon, `layers` = round(d /
//    spacing) (at least 1) grains per column at equal vertical steps d / layers;
//  - radii r_mean (1 + spread u), u uniform in [-1, 1] (seeded), then all scaled so the
//    grains' solid volume is exactly Vs;
//  - grains that the bed would touch are lifted until their centre is a radius clear of
//    it (and of the grain below), so nothing starts overlapping.
// Grains never overlap sideways: columns are `spacing` >= 2 r_max apart (else an error).
// A single layer of grains larger than d stands proud of the original ground; that is
// self-consistent (a layer of spheres of diameter D at spacing s has 1 - n = pi D^2 /
// (6 s^2)) and reported as maxTopAboveGround.
#include "terrain/Geometry.hpp"
#include "terrain/Heightfield.hpp"

#include <array>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace sabo::seeding {

struct SedimentParams {
    double solidVolume = 0;  // m3, Vs
    double porosity = 0.6;   // n, 0 < n < 1
    double spacing = 1.5;    // m, lattice spacing of the grain columns
    double radiusSpread = 0.05;  // relative half-width of the radius distribution, [0, 0.5)
    std::uint64_t seed = 1;
};

struct SedimentBed {
    double thickness = 0;    // m, d: how far the terrain under the zone is lowered
    double planArea = 0;     // m2 of the columns
    double bulkVolume = 0;   // m3, Vs / (1 - n)
    double solidVolume = 0;  // m3, of the grains
    std::vector<std::array<double, 3>> centres;  // m
    std::vector<double> radii;                   // m
    double maxLift = 0;      // m, the largest lift any grain needed to clear the bed
    double maxTopAboveGround = 0;  // m, highest grain top above the original ground
};

// Signed distance from a point to the lowered bed (> 0 above it); may return any value
// >= `radius` when the bed is farther than `radius`.
using BedDistance = std::function<double(const std::array<double, 3>& p, double radius)>;

// `bedDistance` describes the lowered terrain actually used by the solver (e.g. the
// terrain mesh with its nodes inside the zone lowered by `thickness`); when empty, the
// bed is taken as the DEM lowered by d everywhere (sampled under each grain).
// Throws sabo::InputError naming `where` when a parameter is out of range, no column
// fits, or grains of the needed size do not fit the lattice (with what to change).
SedimentBed seedSediment(const Heightfield& dem, const std::vector<Ring>& polygon, const SedimentParams& params,
                         const std::string& where, const BedDistance& bedDistance = {});

// The thickness d alone (for lowering the terrain mesh before seeding against it).
double sedimentThickness(const Heightfield& dem, const std::vector<Ring>& polygon, const SedimentParams& params,
                         const std::string& where);

}  // namespace sabo::seeding
