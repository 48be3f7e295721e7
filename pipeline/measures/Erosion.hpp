#pragma once
// Erosion and flow depth at a monitoring point (docs/yohutagawa.md, analysis item 2):
// the bed surface is the top of the sediment grains around the monitor; erosion depth
// is its initial elevation minus its current one; flow depth is the slurry surface
// (top of the SPH particles around the monitor) above the bed.
#include "terrain/Geometry.hpp"

#include <array>
#include <optional>
#include <vector>

namespace sabo::analysis {

struct Spheres {
    std::vector<std::array<double, 3>> centre;  // m
    std::vector<double> radius;                 // m (0 for SPH particles: their centre is the top)
};

// Mean of the tops (z + r) of the `topCount` highest spheres whose centre lies within
// `radius` (plan) of `at`: robust to a single grain resting on the surface, and equal to
// the layer top for a flat packed layer. nullopt when none lies that close.
std::optional<double> surfaceElevation(const Spheres& s, Vec2 at, double radius, std::size_t topCount = 3);

struct MonitorSample {
    double time;                      // s
    std::optional<double> bed;        // m, bed surface (grains), nullopt when all have gone
    std::optional<double> flowTop;    // m, slurry surface
    double erosionDepth;              // m, initial bed - current bed (>0: eroded)
    double flowDepth;                 // m, max(0, flowTop - bed); 0 without slurry
};

// One sample; `initialBed` is the bed surface at t = 0; when every grain is gone the bed
// falls back to `groundBelow` (the terrain under the sediment layer).
MonitorSample monitorSample(double time, const Spheres& grains, const Spheres& slurry, Vec2 at, double radius,
                            double initialBed, double groundBelow);

// When a history settles: the earliest sample time from which every later value stays
// within `tolerance` of the last one. nullopt when only the last sample does (still
// changing at the end of the run) or the series is empty.
std::optional<double> stabilisationTime(const std::vector<double>& times, const std::vector<double>& values,
                                        double tolerance);

}  // namespace sabo::analysis
