#pragma once
// Hazard maxima of a terrain run (issue 5 probes, issue 6 maps): for every DEM cell the
// largest slurry flow depth, flow speed and dynamic pressure rho v^2 seen at any sampled
// instant -- the maps RAMMS and r.avaflow users read (RAMMS::Debris Flow manual, "max
// values"). Sampled with every probes.csv row, carried through checkpoints, written as
// GeoTIFFs in the DEM's CRS at the end of the run.
//
// Flow depth is the slurry's volume per area (each particle's volume, Solver::
// particleVolumes(), shared among the four surrounding cell centres, as the deposit in
// measures/Deposition.hpp), so a uniform layer of particles gives its thickness, not the
// height of its highest particle. Speed and pressure are the largest of the particles
// whose plan position falls in the cell; the pressure's density is mass / that volume.
#include "solver/core/Particles.hpp"
#include "terrain/Heightfield.hpp"

#include <filesystem>
#include <string>
#include <vector>

namespace sabo {

class HazardMaxima {
public:
    // dem: as build-terrain wrote it (CRS coordinates); origin: CRS position of the
    // solver's local origin (x_crs = x_local + origin).
    HazardMaxima(Heightfield dem, Vec2 origin);

    // volume: each particle's volume, m^3 (Solver::particleVolumes()).
    void sample(const solver::Particles& slurry, const std::vector<double>& volume);

    // NaN off the terrain, 0 where nothing passed.
    const Heightfield& maxFlowDepth() const { return depth_; }  // m
    const Heightfield& maxSpeed() const { return speed_; }      // m/s
    const Heightfield& maxPressure() const { return pressure_; }  // Pa

    // hazardMapFiles() (measures/RunFiles.hpp) in `dir`.
    void write(const std::filesystem::path& dir) const;

    // The three maps as one flat array, for checkpoints; restore() throws
    // std::runtime_error if the array does not fit this DEM.
    std::vector<double> state() const;
    void restore(const std::vector<double>& state);

private:
    Heightfield dem_;
    Vec2 origin_;
    Heightfield depth_, speed_, pressure_;
};

}  // namespace sabo
