#include "solver/core/Material.hpp"

#include "solver/core/Validate.hpp"

namespace sabo::solver {

void MaterialParams::validate(const std::string& where0) const {
    using namespace detail;
    const std::string where = where0.empty() ? "material '" + name + "'" : where0;
    requireGreater(where, "rho0", rho0, 0.0, "> 0 kg/m^3");
    requireGreater(where, "c0", c0, 0.0, "> 0 m/s (use >= 10 x the expected maximum speed)");
    requireInRange(where, "gamma", gamma, 1.0, 15.0);
    requireAtMost(where, "p_cut", p_cut, 0.0, "<= 0 Pa");
    if (model == MaterialModel::Null) {
        requireAtLeast(where, "mu", mu, 0.0, ">= 0 Pa s");
        requireAtLeast(where, "tau_y", tau_y, 0.0, ">= 0 Pa");
        requireGreater(where, "papanastasiou_m", papanastasiou_m, 0.0, "> 0 s");
        requireAtLeast(where, "mu_max", mu_max, mu, ">= mu");
    } else {
        requireGreater(where, "shear_modulus", shear_modulus, 0.0, "> 0 Pa for elastic_plastic_hydro");
        requireAtLeast(where, "yield_stress", yield_stress, 0.0, ">= 0 Pa");
        requireAtLeast(where, "hardening_modulus", hardening_modulus, 0.0, ">= 0 Pa");
    }
}

}  // namespace sabo::solver
