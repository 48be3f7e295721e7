#pragma once
// Adaptive time step (docs/physics.md section 7):
//   dt = min( C_cfl h / (c_max + |v|_max),  0.25 sqrt(h / |a|_max),
//             0.125 h^2 / nu_max,  dt_contact,  dt_max )
// with nu = mu_eff / rho the largest kinematic (effective) viscosity.
#include <string_view>

namespace sabo::solver {

enum class StepCriterion { Cfl, Force, Viscous, Contact, Maximum };

std::string_view toString(StepCriterion c);

struct StepLimit {
    double dt;
    StepCriterion criterion;
};

struct StepInputs {
    double h, cfl;
    double cMax, vMax, aMax, nuMax;  // m/s, m/s, m/s^2, m^2/s
    double dtContact, dtMax;         // s (infinity when not limiting)
};

StepLimit chooseTimeStep(const StepInputs& in);

}  // namespace sabo::solver
