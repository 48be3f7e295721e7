#pragma once
// Flow probes of a terrain run, sampled with every probes.csv row (issue 5): the front's
// chainage along the thalweg, the fastest particle, and the slurry depth above the
// ground at each monitor. Front velocity is d(chainage)/dt of the series (analyse).
#include "pipeline/SimulateSetup.hpp"
#include "pipeline/analysis/Thalweg.hpp"

#include <optional>
#include <string>
#include <vector>

namespace sabo {

class FlowProbes {
public:
    // L0: particle spacing (m); monitors average the slurry top over 2 L0 around them.
    FlowProbes(const TerrainRun& run, double L0);

    std::vector<std::string> columns() const;
    std::vector<double> sample(const solver::Particles& p) const;

private:
    std::optional<analysis::Thalweg> thalweg_;
    std::vector<TerrainRun::Monitor> monitors_;
    double L0_;
};

}  // namespace sabo
