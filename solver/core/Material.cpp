#include "solver/core/Material.hpp"

#include "solver/core/Validate.hpp"

namespace sabo::solver {

void MaterialParams::validate(const std::string& where0) const {
    const std::string where = where0.empty() ? "material '" + name + "'" : where0;
    SABO_EXPECT(where, rho0 > 0.0, rho0);
    SABO_EXPECT(where, c0 > 0.0, c0);
    SABO_EXPECT(where, gamma >= 1.0 && gamma <= 15.0, gamma);
    SABO_EXPECT(where, p_cut <= 0.0, p_cut);
    if (model == MaterialModel::Null) {
        SABO_EXPECT(where, mu >= 0.0, mu);
        SABO_EXPECT(where, tau_y >= 0.0, tau_y);
        SABO_EXPECT(where, papanastasiou_m > 0.0, papanastasiou_m);
        SABO_EXPECT(where, mu_max >= mu, mu_max);
    } else {
        SABO_EXPECT(where, shear_modulus > 0.0, shear_modulus);
        SABO_EXPECT(where, yield_stress >= 0.0, yield_stress);
        SABO_EXPECT(where, hardening_modulus >= 0.0, hardening_modulus);
    }
}

}  // namespace sabo::solver
