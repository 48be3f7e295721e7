#pragma once
// Flow probes of a terrain run, sampled with every probes.csv row (issue 5): the front's
// chainage along the thalweg, the fastest particle, and at each monitor the slurry depth
// above the bed and (grains simulated) the erosion depth of the bed; and the number of
// sediment grains that have left their sediment zones. Front velocity is d(chainage)/dt of
// the series (analyse). Monitor quantities use analyse's definitions
// (measures/Erosion.hpp, docs/yohutagawa.md analysis item 2) and its plan radius
// (analyse.monitor_radius), so the probe columns and analyse's snapshot histories agree.
#include "pipeline/simulate/SimulateSetup.hpp"
#include "pipeline/measures/Thalweg.hpp"
#include "solver/dem/Grains.hpp"

#include <optional>
#include <string>
#include <vector>

namespace sabo {

class FlowProbes {
public:
    // monitorRadius: plan radius (m) of the bed and slurry surfaces around a monitor.
    // grainsSimulated: the sediment grains of run.sediments are in the run (as its last
    // grains, in seeding order), so the erosion and grains-left columns exist.
    FlowProbes(const TerrainRun& run, double monitorRadius, bool grainsSimulated);

    std::vector<std::string> columns() const;
    // volume: each particle's volume, m^3 (Solver::particleVolumes()); g: the run's grains
    // (ignored without grainsSimulated), released: how many it started with (in g plus the
    // outflow: the sediment grains are those with the last ids, whichever have left);
    // fastest: the largest particle speed (m/s), which the run computes once per row for
    // its Mach check too. A sediment grain that left through the outflow has left its zone.
    std::vector<double> sample(const solver::Particles& p, const std::vector<double>& volume,
                               const solver::dem::Grains& g, std::size_t released, double fastest) const;

private:
    struct Monitor {
        TerrainRun::Monitor at;
        double initialBed = 0, bedBottom = 0;  // m: bed surface at t = 0, bottom of the sediment under it
    };
    std::optional<analysis::Thalweg> thalweg_;
    std::vector<Monitor> monitors_;
    double radius_;
    bool grains_;
    std::vector<std::vector<Ring>> sedimentRings_;
    std::vector<bool> seededInside_;  // per sediment grain, seeding order: its centre starts in its zone
    std::size_t seededInsideCount_ = 0;
};

}  // namespace sabo
