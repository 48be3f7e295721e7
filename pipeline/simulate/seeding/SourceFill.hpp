#pragma once
// Seeding the source zone with SPH slurry (docs/yohutagawa.md: ~11,300 particles at
// L0 ~ 0.8 m for 5,800 m3). Particles sit on a cubic lattice of spacing L0 in columns
// over the polygon; each carries L0^3, so the seeded volume is count x L0^3 and is
// matched to the zone's volume by choosing the count:
//  - Level: the slurry fills the polygon up to a horizontal level, like water ponded
//    behind the source's rim (deepest where the ground is lowest); the level is found
//    exactly by taking the lattice sites lowest first;
//  - Layer: a layer of uniform thickness V / A over the ground, its partial top layer
//    spread evenly over the columns by error diffusion.
// The lowest particle of a column sits half a spacing above the ground, measured
// normal to the local slope, so no particle starts inside the terrain.
#include "terrain/Geometry.hpp"
#include "terrain/Heightfield.hpp"

#include <array>
#include <string>
#include <vector>

namespace sabo::seeding {

enum class FillRule { Level, Layer };
FillRule fillRuleFromString(const std::string& s, const std::string& where);  // "level" | "layer"
std::string toString(FillRule r);

struct SourceFill {
    std::vector<std::array<double, 3>> positions;  // m, terrain CRS
    double particleVolume = 0;                     // m3 each (L0^3)
    double volume = 0;                             // m3 seeded
    double level = 0;                              // m, Level rule: the fill level
    double meanDepth = 0;                          // m, volume / plan area
    double planArea = 0;                           // m2 of the columns
};

// Throws sabo::InputError naming `where` when the polygon holds no lattice column, the
// volume cannot be reached within 1% (L0 too coarse for the zone), or inputs are out of
// range (volume > 0, L0 > 0).
SourceFill fillSource(const Heightfield& dem, const std::vector<Ring>& polygon, double volume, double L0,
                      FillRule rule, const std::string& where);

}  // namespace sabo::seeding
