#pragma once
// The basal resistance law of one wall part for the fluid (docs/physics.md 5b; the stress
// itself in solver/walls/BasalLaw.hpp). Grains keep their own DEM-wall contact (section 3).
#include <limits>
#include <string>

namespace sabo::solver {

enum class BasalLawKind {
    FreeSlip,             // no shear stress, mirror images reflect the velocity
    NoSlip,               // mirror images carry 2 v_wall - v in the viscous terms (artificial
                          // viscosity, velocity gradient; Adami et al. 2012, section 2.3);
                          // continuity keeps the reflection. No shear law.
    Coulomb,              // S = mu(u) N
    Voellmy,              // S = mu N + rho g u^2 / xi (+ cohesion)
    PorePressureCoulomb,  // S = mu (1 - lambda(t)) N
};

struct BasalLaw {
    BasalLawKind law = BasalLawKind::FreeSlip;
    double mu = 0.0;  // friction coefficient (Coulomb, Voellmy, pore-pressure Coulomb), [0, 2]
    // Coulomb with velocity weakening (Lucas, Mangeney & Ampuero 2014): mu(u) = mu_w +
    // (mu - mu_w) / (1 + u / U_w). U_w = inf: constant mu.
    double mu_weakened = 0.0;                                          // mu_w, [0, mu]
    double weakening_speed = std::numeric_limits<double>::infinity();  // U_w, m/s, > 0
    double xi = std::numeric_limits<double>::infinity();               // Voellmy's turbulence coefficient, m/s2, > 0
    double cohesion = 0.0;                                             // Voellmy (RAMMS) cohesion C, Pa, >= 0
    // Pore-pressure Coulomb: lambda(t) = p_b / N = lambda0 exp(-t / T).
    double pore_pressure_ratio = 0.0;                                  // lambda0, [0, 1)
    double pore_pressure_relaxation = std::numeric_limits<double>::infinity();  // T, s, > 0; inf: constant

    bool noSlip() const { return law == BasalLawKind::NoSlip; }
    // A shear stress acts (the laws other than free and no slip).
    bool resists() const { return law != BasalLawKind::FreeSlip && law != BasalLawKind::NoSlip; }
    // Throws sabo::InputError naming `where` for a value out of its range.
    void validate(const std::string& where) const;
};

}  // namespace sabo::solver
