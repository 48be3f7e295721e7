#include "solver/core/SolverConfig.hpp"

#include "solver/core/Validate.hpp"

namespace sabo::solver {

void SolverConfig::validate(const std::string& where) const {
    using namespace detail;
    if (dim != 2 && dim != 3) rangeError(where, "dim", "2 or 3", dim);
    requireGreater(where, "particle_spacing", particle_spacing, 0.0, "> 0 m");
    requireGreater(where, "h_over_L0", h_over_L0, 1.0, "in (1, 2]");
    requireAtMost(where, "h_over_L0", h_over_L0, 2.0, "in (1, 2]");
    requireGreater(where, "cfl", cfl, 0.0, "in (0, 0.5]");
    requireAtMost(where, "cfl", cfl, 0.5, "in (0, 0.5]");
    requireGreater(where, "dt_max", dt_max, 0.0, "> 0 s");
    requireInRange(where, "av_alpha", av_alpha, 0.0, 1.0);
    requireInRange(where, "av_beta", av_beta, 0.0, 2.0);
    requireInRange(where, "delta_sph", delta_sph, 0.0, 0.5);
    requireInRange(where, "contact.penalty_alpha", contact.penalty_alpha, 0.0, 10.0);
    requireInRange(where, "contact.sofscl", contact.sofscl, 0.0, 1.0);
    requireInRange(where, "contact.friction", contact.friction, 0.0, 2.0);
    requireAtLeast(where, "contact.friction_weakened", contact.friction_weakened, 0.0, ">= 0");
    requireAtMost(where, "contact.friction_weakened", contact.friction_weakened, contact.friction,
                  "at most contact.friction (weakening lowers mu from its value at rest)");
    requireGreater(where, "contact.friction_weakening_speed", contact.friction_weakening_speed, 0.0, "> 0 m/s");
    requireInRange(where, "contact.damping_ratio", contact.damping_ratio, 0.0, 1.0);
    requireAtLeast(where, "reorder_interval", reorder_interval, 1.0, ">= 1");
}

}  // namespace sabo::solver
