#include "solver/boundary/Outflow.hpp"

#include <atomic>
#include <cstring>
#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include "core/Error.hpp"

namespace sabo::solver {

void requireInside(const OutflowBoundary& b, const std::vector<Vec3>& x, const std::vector<std::int64_t>& id,
                   std::string_view what, std::string_view remedy) {
    for (std::size_t i = 0; i < x.size(); ++i)
        if (b.outside(x[i]))
            throw InputError(fmt::format("{} {} at ({:.3f}, {:.3f}, {:.3f}) m starts outside the outflow boundary: it "
                                         "would leave the run at once; {}",
                                         what, id[i], x[i].x(), x[i].y(), x[i].z(), remedy));
}

void warnIfBelowFloor(const OutflowBoundary& b, const Vec3& x, std::int64_t id, const char* what) {
    static std::atomic<bool> particle{false}, grain{false};
    std::atomic<bool>& once = std::strcmp(what, "grain") == 0 ? grain : particle;
    if (once.load() || !b.belowFloorOnly(x)) return;
    once = true;
    spdlog::warn("outflow: {} {} at ({:.3f}, {:.3f}, {:.3f}) m is over the model but below the outflow floor z = {:.3f} m: "
                 "it went through the walls (a leak), not over the model's edge; removed and counted as outflow "
                 "(further such removals are not logged)",
                 what, id, x.x(), x.y(), x.z(), b.floorZ);
}

}  // namespace sabo::solver
