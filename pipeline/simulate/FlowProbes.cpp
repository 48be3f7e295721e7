#include "pipeline/simulate/FlowProbes.hpp"

#include "pipeline/measures/Erosion.hpp"
#include "pipeline/measures/FrontTracker.hpp"
#include "pipeline/measures/RunFiles.hpp"

#include <cmath>
#include <stdexcept>

namespace sabo {

namespace {
// Particles farther than this from the thalweg (m) are splashes on the hillsides, not the flow head.
constexpr double kFrontCorridor = 60.0;

bool insideAny(const std::vector<std::vector<Ring>>& zones, Vec2 p) {
    for (const auto& rings : zones)
        if (insidePolygon(rings, p)) return true;
    return false;
}
}  // namespace

FlowProbes::FlowProbes(const TerrainRun& run, double monitorRadius, bool grainsSimulated)
    : radius_(monitorRadius), grains_(grainsSimulated) {
    if (run.thalweg.size() >= 2) {
        std::vector<Vec2> line;
        for (const auto& p : run.thalweg) line.push_back({p[0], p[1]});
        thalweg_.emplace(std::move(line));
    }
    analysis::Spheres seeded;
    for (const auto& s : run.sediments) {
        sedimentRings_.push_back(s.rings);
        for (std::size_t i = 0; i < s.centres.size(); ++i) {
            const solver::Vec3& c = s.centres[i];
            seeded.centre.push_back({c.x(), c.y(), c.z()});
            seeded.radius.push_back(s.radii[i]);
            seededInside_.push_back(insidePolygon(s.rings, {c.x(), c.y()}));
            seededInsideCount_ += seededInside_.back() ? 1 : 0;
        }
    }
    for (const auto& m : run.monitors) {
        Monitor x{m, m.ground, m.ground};
        if (grains_) {  // the bed at t = 0: the seeded grains' top (as analyse takes it)
            if (const auto top = analysis::surfaceElevation(seeded, {m.x, m.y}, radius_)) {
                x.initialBed = *top;
                for (std::size_t k = 0; k < seeded.centre.size(); ++k)
                    if (std::hypot(seeded.centre[k][0] - m.x, seeded.centre[k][1] - m.y) <= radius_)
                        x.bedBottom = std::min(x.bedBottom, seeded.centre[k][2] - seeded.radius[k]);
            }
        }
        monitors_.push_back(x);
    }
}

std::vector<std::string> FlowProbes::columns() const {
    std::vector<std::string> c = {"max_speed_m_s"};
    if (thalweg_) c.push_back(kFrontChainageColumn);
    for (const auto& m : monitors_) c.push_back(flowDepthColumn(m.at.name));
    if (grains_) {
        for (const auto& m : monitors_) c.push_back(erosionDepthColumn(m.at.name));
        c.push_back(kGrainsLeftColumn);
    }
    return c;
}

std::vector<double> FlowProbes::sample(const solver::Particles& p, const std::vector<double>& volume,
                                       const solver::dem::Grains& g, std::size_t released, double fastest) const {
    std::vector<double> out;
    out.push_back(fastest);
    if (thalweg_) {
        std::vector<Vec2> plan;
        plan.reserve(p.size());
        for (const auto& x : p.x) plan.push_back({static_cast<double>(x.x()), static_cast<double>(x.y())});
        analysis::FrontOptions o;
        o.maxOffset = kFrontCorridor;
        out.push_back(analysis::frontChainage(*thalweg_, plan, o));
    }
    // The sediment grains are the run's last ones, in seeding order: ids first ... released - 1.
    if (grains_ && released < seededInside_.size())
        throw std::logic_error("FlowProbes: the run has fewer grains than the sediment zones seeded");
    const std::int64_t first = std::int64_t(released) - std::int64_t(seededInside_.size());
    auto sediment = [&](std::size_t k) { return g.id[k] >= first && g.id[k] < std::int64_t(released); };
    std::vector<analysis::MonitorSample> at;
    for (const auto& m : monitors_) {
        analysis::Spheres slurry, bed;
        for (std::size_t i = 0; i < p.size(); ++i)
            if (std::hypot(p.x[i].x() - m.at.x, p.x[i].y() - m.at.y) <= radius_) {
                slurry.centre.push_back({p.x[i].x(), p.x[i].y(), p.x[i].z()});
                // The top of the particle's own cube (as analyse, from the snapshots' volume).
                slurry.radius.push_back(0.5 * std::cbrt(volume[i]));
            }
        if (grains_)
            for (std::size_t k = 0; k < g.size(); ++k)
                if (sediment(k) && std::hypot(g.x[k].x() - m.at.x, g.x[k].y() - m.at.y) <= radius_)
                    bed.centre.push_back({g.x[k].x(), g.x[k].y(), g.x[k].z()}), bed.radius.push_back(g.radius[k]);
        at.push_back(analysis::monitorSample(0.0, bed, slurry, {m.at.x, m.at.y}, radius_, m.initialBed, m.bedBottom));
    }
    for (const auto& s : at) out.push_back(s.flowDepth);
    if (grains_) {
        for (const auto& s : at) out.push_back(s.erosionDepth);
        std::size_t stayed = 0;
        for (std::size_t k = 0; k < g.size(); ++k)
            if (sediment(k) && seededInside_[std::size_t(g.id[k] - first)] &&
                insideAny(sedimentRings_, {g.x[k].x(), g.x[k].y()}))
                ++stayed;
        out.push_back(static_cast<double>(seededInsideCount_ - stayed));
    }
    return out;
}

}  // namespace sabo
