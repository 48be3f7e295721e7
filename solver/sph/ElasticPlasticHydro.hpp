#pragma once
// Elastic-plastic-hydrodynamic slurry (LS-DYNA MAT_010 "MEPH"; docs/physics.md section 2.1):
// hypo-elastic deviatoric stress with the Jaumann rate and J2 radial return
// (Wilkins 1964; Simo & Hughes 1998, Computational Inelasticity, box 3.1):
//   s* = s^n + dt [2 G D' + Omega s^n - s^n Omega]
//   sigma_eq* = sqrt(1.5 s*:s*),  sigma_y = sigma_y0 + E_h eps_p
//   if sigma_eq* > sigma_y: d_eps_p = (sigma_eq* - sigma_y)/(3G + E_h),
//                            s = (sigma_y + E_h d_eps_p)/sigma_eq* s*
#include "solver/core/Material.hpp"
#include "solver/core/Vec3.hpp"

namespace sabo::solver::elastic_plastic_hydro {

struct State {
    Sym3 s;            // deviatoric stress, Pa
    double epsp = 0;   // accumulated effective plastic strain
};

// Von Mises equivalent stress sqrt(3/2 s:s).
double equivalentStress(const Sym3& s);

// One step: D strain rate (its deviator is taken), Omega spin (antisymmetric), dt in s.
State update(const State& old, const Sym3& D, const Mat3& Omega, double dt, const MaterialParams& m);

}  // namespace sabo::solver::elastic_plastic_hydro
