#pragma once
// When the flow has come to rest (simulate.stop_at_rest): the Yohutagawa study simulated
// "about 550 s until it came to rest" (docs/yohutagawa.md), so a terrain run may end there
// instead of stepping a deposit that no longer moves. The rule, checked at every probe
// row: less than `massFraction` of the mass (slurry and grains) moves faster than `speed`,
// continuously for `duration`. A mass fraction rather than the fastest particle, because a
// few splash particles bouncing on a hillside do not make a flow. Its state travels in
// checkpoints, so a resumed run stops at the same row.
#include "pipeline/simulate/SimulateSetup.hpp"
#include "solver/dem/Grains.hpp"

#include <optional>
#include <vector>

namespace sabo {

class RestDetector {
public:
    explicit RestDetector(SimulationCase::RestRule rule) : rule_(rule) {}

    // Mass of slurry and grains faster than the rest speed over their total mass.
    double movingFraction(const solver::Particles& p, const solver::dem::Grains& g) const;
    // Feeds the probe row at `time`; true once the flow has stayed at rest for the duration.
    bool update(double time, double movingFraction);
    // Start of the current stretch at rest, nullopt while moving.
    std::optional<double> restSince() const { return since_; }

    std::vector<double> state() const;  // for checkpoints
    void restore(const std::vector<double>& s);

private:
    SimulationCase::RestRule rule_;
    std::optional<double> since_;
};

}  // namespace sabo
