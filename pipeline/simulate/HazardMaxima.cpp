#include "pipeline/simulate/HazardMaxima.hpp"

#include "pipeline/measures/Deposition.hpp"
#include "pipeline/measures/RunFiles.hpp"
#include "terrain/Raster.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <map>
#include <stdexcept>

namespace sabo {

namespace {
// A map of zeros on the valid cells of `dem`, NaN elsewhere.
Heightfield zerosOn(const Heightfield& dem) {
    Heightfield h = dem;
    for (float& v : h.values())
        if (!std::isnan(v)) v = 0.0f;
    return h;
}
}  // namespace

HazardMaxima::HazardMaxima(Heightfield dem, Vec2 origin)
    : dem_(std::move(dem)), origin_(origin), depth_(zerosOn(dem_)), speed_(depth_), pressure_(depth_) {}

void HazardMaxima::sample(const solver::Particles& p, const std::vector<double>& volume) {
    if (volume.size() != p.size())
        throw std::logic_error(fmt::format("HazardMaxima: {} volumes for {} particles", volume.size(), p.size()));
    analysis::DepositParticles slurry;
    slurry.position.reserve(p.size());
    slurry.volume.reserve(p.size());
    for (std::size_t k = 0; k < p.size(); ++k) {
        slurry.position.push_back({p.x[k].x() + origin_.x, p.x[k].y() + origin_.y});
        slurry.volume.push_back(volume[k]);
    }
    const analysis::Deposit now = analysis::depositFromParticles(dem_, slurry);
    auto& d = depth_.values();
    const auto& n = now.depth.values();
    for (std::size_t c = 0; c < d.size(); ++c)
        if (!std::isnan(d[c])) d[c] = std::max(d[c], n[c]);

    const GridSpec& g = dem_.grid();
    for (std::size_t k = 0; k < p.size(); ++k) {
        const int i = static_cast<int>(std::floor((slurry.position[k].x - g.xmin) / g.cell));
        const int j = static_cast<int>(std::floor((g.ymax - slurry.position[k].y) / g.cell));
        if (i < 0 || j < 0 || i >= g.nx || j >= g.ny || !dem_.valid(i, j)) continue;
        const double v2 = p.v[k].squaredNorm();
        speed_.at(i, j) = std::max(speed_.at(i, j), static_cast<float>(std::sqrt(v2)));
        pressure_.at(i, j) = std::max(pressure_.at(i, j), static_cast<float>(p.m[k] / volume[k] * v2));
    }
}

void HazardMaxima::write(const std::filesystem::path& dir) const {
    const auto& names = hazardMapFiles();
    const std::map<std::string, std::string> meta = {{"SABO_SAMPLING", "maximum over the probes.csv rows"}};
    writeGeoTiff(depth_, dir / names[0], {"maximum slurry flow depth (m), volume per area", "m", meta});
    writeGeoTiff(speed_, dir / names[1], {"maximum flow speed (m/s)", "m/s", meta});
    writeGeoTiff(pressure_, dir / names[2], {"maximum dynamic pressure rho v^2 (Pa)", "Pa", meta});
}

std::vector<double> HazardMaxima::state() const {
    std::vector<double> s;
    s.reserve(3 * depth_.values().size());
    for (const Heightfield* h : {&depth_, &speed_, &pressure_}) s.insert(s.end(), h->values().begin(), h->values().end());
    return s;
}

void HazardMaxima::restore(const std::vector<double>& s) {
    const std::size_t n = depth_.values().size();
    if (s.size() != 3 * n)
        throw std::runtime_error(fmt::format("hazard maxima in the checkpoint hold {} values; this DEM needs {}", s.size(), 3 * n));
    std::size_t k = 0;
    for (Heightfield* h : {&depth_, &speed_, &pressure_})
        for (float& v : h->values()) v = static_cast<float>(s[k++]);
}

}  // namespace sabo
