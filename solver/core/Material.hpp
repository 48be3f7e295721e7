#pragma once
// Material parameters of one SPH phase (docs/physics.md sections 2, 2.1, 2.2). SI units.
// Every run may hold any number of materials; particles refer to them by index.
#include <string>

namespace sabo::solver {

enum class MaterialModel {
    Null,                 // LS-DYNA MAT_009: sigma = -p I + 2 mu_eff D' (Newtonian or Bingham)
    ElasticPlasticHydro,  // LS-DYNA MAT_010 "MEPH": hypo-elastic deviator, radial return
};

struct MaterialParams {
    std::string name = "water";
    MaterialModel model = MaterialModel::Null;

    // Murnaghan EOS, p = k0 [(rho/rho0)^gamma - 1], k0 = rho0 c0^2 / gamma.
    double rho0 = 1000.0;  // reference density, kg/m^3, > 0
    double c0 = 0.0;       // numerical sound speed, m/s, > 0 (>= 10 v_max); no default: case-specific
    double gamma = 7.0;    // Murnaghan exponent, [1, 15]
    double p_cut = 0.0;    // pressure cut-off (minimum pressure), Pa, <= 0; 0 = no tension

    // Null material (docs/physics.md 2.2): Bingham-Papanastasiou viscosity.
    double mu = 1.0e-3;             // dynamic viscosity, Pa s, >= 0
    double tau_y = 0.0;             // Bingham yield stress, Pa, >= 0 (0 = Newtonian)
    double papanastasiou_m = 100.0; // regularisation exponent m, s, > 0
    double mu_max = 1.0e3;          // cap on mu_eff, Pa s, >= mu

    // MEPH (docs/physics.md 2.1).
    double shear_modulus = 0.0;    // G, Pa, > 0 for MEPH
    double yield_stress = 0.0;     // sigma_y0, Pa, >= 0
    double hardening_modulus = 0.0; // E_h, Pa, >= 0

    double bulkModulus() const { return rho0 * c0 * c0 / gamma; }  // k0, Pa

    // The invariants above (Validate.hpp): throws sabo::InputError "<where>: expected
    // <condition> (got <value>)"; `where` "" names the material.
    void validate(const std::string& where) const;
};

}  // namespace sabo::solver
