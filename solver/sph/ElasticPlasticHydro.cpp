#include "solver/sph/ElasticPlasticHydro.hpp"

#include <cmath>

namespace sabo::solver::elastic_plastic_hydro {

double equivalentStress(const Sym3& s) { return std::sqrt(1.5 * s.ddot()); }

State update(const State& old, const Sym3& D, const Mat3& Omega, double dt, const MaterialParams& m) {
    const Mat3 sn = old.s.matrix();
    // Omega s - s Omega is symmetric and traceless for symmetric s, antisymmetric Omega.
    const Mat3 rot = Omega * sn - sn * Omega;
    const Sym3 trial = old.s + (D.deviator() * (2.0 * m.shear_modulus) + Sym3::fromMatrix(rot)) * dt;
    const double seq = equivalentStress(trial);
    const double sy = m.yield_stress + m.hardening_modulus * old.epsp;
    if (seq <= sy) return {trial, old.epsp};
    const double deps = (seq - sy) / (3.0 * m.shear_modulus + m.hardening_modulus);
    const double syNew = sy + m.hardening_modulus * deps;
    return {trial * (syNew / seq), old.epsp + deps};
}

}  // namespace sabo::solver::elastic_plastic_hydro
