#include "solver/boundary/Outflow.hpp"

#include <atomic>
#include <cstring>
#include <spdlog/spdlog.h>

namespace sabo::solver {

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
