#include "solver/dem/DemParams.hpp"

#include "solver/core/Validate.hpp"

namespace sabo::solver::dem {

void GrainMaterial::validate(const std::string& where0) const {
    using namespace detail;
    const std::string where = where0.empty() ? "grain material '" + name + "'" : where0;
    requireGreater(where, "density", density, 0.0, "> 0 kg/m^3");
    requireGreater(where, "youngs_modulus", youngs_modulus, 0.0, "> 0 Pa");
    requireAtLeast(where, "poisson", poisson, 0.0, ">= 0");
    if (!(poisson < 0.5)) rangeError(where, "poisson", "< 0.5 (incompressible grains have no bulk modulus)", poisson);
}

void DemParams::validate(const std::string& where) const {
    using namespace detail;
    if (!(normk != 0.0)) rangeError(where, "normk", "!= 0 (> 0 scaled, < 0 direct N/m)", normk);
    requireInRange(where, "sheark", sheark, 0.0, 10.0);
    requireAtLeast(where, "ndamp", ndamp, 0.0, ">= 0");
    if (!(ndamp < 1.0)) rangeError(where, "ndamp", "< 1 (fraction of critical damping)", ndamp);
    requireAtLeast(where, "tdamp", tdamp, 0.0, ">= 0");
    if (!(tdamp < 1.0)) rangeError(where, "tdamp", "< 1 (fraction of critical damping)", tdamp);
    requireInRange(where, "friction", friction, 0.0, 10.0);
    requireInRange(where, "rolling_friction", rolling_friction, 0.0, 1.0);
    requireGreater(where, "step_fraction", step_fraction, 0.0, "> 0");
    requireAtMost(where, "step_fraction", step_fraction, 0.2, "<= 0.2 (at least 5 steps per contact)");
    requireGreater(where, "skin", skin, 0.0, "> 0");
    requireAtMost(where, "skin", skin, 2.0, "<= 2");
    const std::string w = where + ".wall";
    requireAtLeast(w, "stiffness", wall.stiffness, 0.0, ">= 0 N/m (0 = penalty rule)");
    requireInRange(w, "penalty_alpha", wall.penalty_alpha, 0.0, 10.0);
    requireInRange(w, "sofscl", wall.sofscl, 0.0, 1.0);
    if (wall.stiffness == 0.0 && wall.penalty_alpha == 0.0 && wall.sofscl == 0.0)
        rangeError(w, "stiffness", "> 0 when penalty_alpha and sofscl are both 0", wall.stiffness);
    requireInRange(w, "sheark", wall.sheark, 0.0, 10.0);
    requireAtLeast(w, "damping", wall.damping, 0.0, ">= 0");
    if (!(wall.damping < 1.0)) rangeError(w, "damping", "< 1 (fraction of critical damping)", wall.damping);
    requireInRange(w, "friction", wall.friction, 0.0, 10.0);
    requireInRange(w, "rolling_friction", wall.rolling_friction, 0.0, 1.0);
}

}  // namespace sabo::solver::dem
