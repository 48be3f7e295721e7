#include "pipeline/simulate/seeding/SourceFill.hpp"

#include "pipeline/simulate/seeding/Columns.hpp"
#include "core/Error.hpp"

#include <fmt/format.h>

#include <cmath>
#include <queue>

namespace sabo::seeding {

FillRule fillRuleFromString(const std::string& s, const std::string& where) {
    if (s == "level") return FillRule::Level;
    if (s == "layer") return FillRule::Layer;
    throw InputError(fmt::format("{} = '{}': expected 'level' or 'layer'", where, s));
}

std::string toString(FillRule r) { return r == FillRule::Level ? "level" : "layer"; }

namespace {

// Level rule: water ponds from the bottom up, so the lattice sites are taken lowest
// first (ties by column order) until the count is reached. This finds the fill level
// exactly, where a bisection on the level would stall on flat ground (where every
// column crosses the level at once).
std::vector<int> countsBelowLevel(const std::vector<Column>& cols, std::size_t target, double L0, double& level) {
    using Site = std::pair<double, std::size_t>;  // (z, column)
    std::priority_queue<Site, std::vector<Site>, std::greater<>> next;
    for (std::size_t c = 0; c < cols.size(); ++c) next.push({cols[c].firstZ, c});
    std::vector<int> n(cols.size(), 0);
    level = -1e300;
    for (std::size_t k = 0; k < target; ++k) {
        const auto [z, c] = next.top();
        next.pop();
        ++n[c];
        level = z + 0.5 * L0;  // the top of the highest particle so far
        next.push({z + L0, c});
    }
    return n;
}

// Layer rule: `target` particles over the columns, floor(target / columns) each and the
// remainder spread by error diffusion along the lattice order.
std::vector<int> uniformCounts(std::size_t columns, std::size_t target) {
    std::vector<int> n(columns);
    const double perColumn = static_cast<double>(target) / static_cast<double>(columns);
    double carried = 0;
    std::size_t placed = 0;
    for (std::size_t c = 0; c < columns; ++c) {
        carried += perColumn;
        const auto k = static_cast<std::size_t>(std::floor(carried + 1e-9));
        n[c] = static_cast<int>(k);
        carried -= static_cast<double>(k);
        placed += k;
    }
    if (placed < target) n.back() += static_cast<int>(target - placed);  // round-off only
    return n;
}

}  // namespace

SourceFill fillSource(const Heightfield& dem, const std::vector<Ring>& polygon, double volume, double L0,
                      FillRule rule, const std::string& where) {
    if (!(volume > 0)) throw InputError(fmt::format("{}: volume must be > 0 m3 (got {})", where, volume));
    if (!(L0 > 0)) throw InputError(fmt::format("{}: particle spacing must be > 0 m (got {})", where, L0));
    const std::vector<Column> cols = latticeColumns(dem, polygon, L0, 0.5 * L0);
    if (cols.empty())
        throw InputError(fmt::format("{}: no lattice column of spacing {} m lies inside the zone on the terrain", where, L0));

    SourceFill out;
    out.particleVolume = L0 * L0 * L0;
    const auto target = static_cast<std::size_t>(std::llround(volume / out.particleVolume));
    std::vector<int> counts;
    if (rule == FillRule::Layer) {
        counts = uniformCounts(cols.size(), target);
    } else {
        counts = countsBelowLevel(cols, target, L0, out.level);
    }
    for (std::size_t c = 0; c < cols.size(); ++c)
        for (int k = 0; k < counts[c]; ++k) out.positions.push_back({cols[c].x, cols[c].y, cols[c].firstZ + k * L0});

    out.volume = static_cast<double>(out.positions.size()) * out.particleVolume;
    out.planArea = static_cast<double>(cols.size()) * L0 * L0;
    out.meanDepth = out.volume / out.planArea;
    if (std::abs(out.volume - volume) > 0.01 * volume)
        throw InputError(fmt::format("{}: {} particles of {} m spacing hold {:.1f} m3, not within 1% of {} m3; "
                                     "use a smaller spacing",
                                     where, out.positions.size(), L0, out.volume, volume));
    return out;
}

}  // namespace sabo::seeding
