#pragma once
// What `pipeline simulate` wrote into DIR/simulate[-SCENARIO]/, opened for analysis:
// summary.json (local origin, parts), probes.csv, the particle snapshots
// snapshots/particles_NNNNNN.h5 and, once the grains are coupled, the grain snapshots
// snapshots/grains_NNNNNN.h5 (same indices and times; solver/io/GrainSnapshot.hpp). Runs
// before the coupling only have grains.h5, the grains as seeded.
// Frames are returned in the terrain CRS (plan x_crs = x_local + origin), the frame of
// the DEM and the zones.
#include "pipeline/analyse/ProbeTable.hpp"
#include "solver/boundary/Outflow.hpp"
#include "terrain/Geometry.hpp"

#include <nlohmann/json.hpp>

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace sabo::analysis {

// One snapshot of one phase: SPH particles (radius 0) or grains.
struct Frame {
    double time = 0;                 // s
    std::vector<Vec2> plan;          // m, terrain CRS
    std::vector<double> z;           // m
    std::vector<double> speed;       // m/s
    std::vector<double> mass;        // kg
    std::vector<double> volume;      // m3: SPH mass / density; grain sphere volume (solid)
    std::vector<double> radius;      // m: grains; 0 for SPH particles
    std::vector<std::int64_t> id;
    // SPH particles: the fluid fraction (the liquid's share of `volume`; 1 without the
    // locally averaged coupling); empty for grains.
    std::vector<double> fluidFraction;
    // What of this phase had left the run through simulate's outflow boundary by then (the
    // snapshot's attributes; zero for older runs): released = this frame + outflow.
    solver::OutflowTally outflow;
    std::size_t size() const { return plan.size(); }
    double totalMass() const;
    void add(Vec2 plan, double z, double speed, double mass, double volume, double radius, std::int64_t id);
};

struct SimulateRun {
    std::filesystem::path dir;  // DIR/simulate or DIR/simulate-NAME
    std::string scenario;       // "" for the base case
    nlohmann::json summary;
    Vec2 origin;                // terrain CRS of the local origin
    std::vector<std::string> parts;              // wall parts ("terrain", structures)
    std::vector<std::filesystem::path> particleSnapshots;  // in index order
    std::vector<std::filesystem::path> grainSnapshots;     // empty before the coupling
    std::filesystem::path seededGrains;                    // grains.h5, "" when absent
    ProbeTable probes;

    bool grainsSimulated() const { return !grainSnapshots.empty(); }
    // The fluid carried its volume fraction (coupling.model = "locally_averaged", summary.json).
    bool locallyAveraged() const { return summary.value("coupling_model", std::string()) == "locally_averaged"; }
    Frame particles(std::size_t index) const;
    // Grain snapshot `index`; before the coupling index 0 reads grains.h5 (at rest) and
    // other indices throw. Empty frame when the run has no grains at all.
    Frame grains(std::size_t index) const;
};

// Opens DIR/simulate[-scenario]. Throws InputError naming the folder or file and the
// command that makes it when the run is absent, interrupted (only .partial exists),
// lacks summary.json, probes.csv or snapshots, or when grain and particle snapshot
// counts differ.
SimulateRun openSimulateRun(const std::filesystem::path& outDir, const std::string& scenario,
                            const std::string& caseFile);

// Scenario names of the finished runs in DIR: "" for DIR/simulate, NAME for each
// DIR/simulate-NAME with a summary.json; base first, then by name.
std::vector<std::string> finishedScenarios(const std::filesystem::path& outDir);

}  // namespace sabo::analysis
