#include "pipeline/FlowProbes.hpp"

#include "pipeline/analysis/Erosion.hpp"
#include "pipeline/analysis/FrontTracker.hpp"

#include <cmath>

namespace sabo {

namespace {
// Particles farther than this from the thalweg (m) are splashes on the hillsides, not the flow head.
constexpr double kFrontCorridor = 60.0;
}  // namespace

FlowProbes::FlowProbes(const TerrainRun& run, double L0) : monitors_(run.monitors), L0_(L0) {
    if (run.thalweg.size() >= 2) {
        std::vector<Vec2> line;
        for (const auto& p : run.thalweg) line.push_back({p[0], p[1]});
        thalweg_.emplace(std::move(line));
    }
}

std::vector<std::string> FlowProbes::columns() const {
    std::vector<std::string> c = {"max_speed_m_s"};
    if (thalweg_) c.push_back("front_chainage_m");
    for (const auto& m : monitors_) c.push_back(m.name + "_flow_depth_m");
    return c;
}

std::vector<double> FlowProbes::sample(const solver::Particles& p) const {
    std::vector<double> out;
    double vmax = 0;
    for (const auto& v : p.v) vmax = std::max(vmax, static_cast<double>(v.norm()));
    out.push_back(vmax);
    if (thalweg_) {
        std::vector<Vec2> plan;
        plan.reserve(p.size());
        for (const auto& x : p.x) plan.push_back({static_cast<double>(x.x()), static_cast<double>(x.y())});
        analysis::FrontOptions o;
        o.maxOffset = kFrontCorridor;
        out.push_back(analysis::frontChainage(*thalweg_, plan, o));
    }
    for (const auto& m : monitors_) {
        analysis::Spheres slurry;
        for (const auto& x : p.x)
            if (std::hypot(x.x() - m.x, x.y() - m.y) <= 2 * L0_) slurry.centre.push_back({x.x(), x.y(), x.z()}), slurry.radius.push_back(0.5 * L0_);
        const auto top = analysis::surfaceElevation(slurry, {m.x, m.y}, 2 * L0_);
        out.push_back(top ? std::max(0.0, *top - m.ground) : 0.0);
    }
    return out;
}

}  // namespace sabo
