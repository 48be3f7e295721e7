#pragma once
// Fluid drag on a grain in a bed of porosity eps (docs/physics.md section 4):
//   F_d = beta V (u - v) / (1 - eps), V the grain volume, u the fluid and v the grain velocity,
//   eps < 0.8, Ergun (1952):  beta = 150 (1-eps)^2 mu / (eps (phi d)^2) + 1.75 (1-eps) rho |u-v| / (phi d)
//   eps >= 0.8, Wen & Yu (1966): beta = 0.75 C_d eps^-2.65 eps (1-eps) rho |u-v| / (phi d),
//   C_d of Brown & Lawler (2003), J. Environ. Eng. 129, eq. 19, with Re = eps rho |u-v| phi d / mu:
//   C_d = 24/Re (1 + 0.150 Re^0.681) + 0.407 / (1 + 8710/Re).
// Or, for the whole range of eps (coupling.drag_law = "di_felice"), Di Felice (1994), Int. J.
// Multiphase Flow 20:153, eqs. 8-10, a correlation of fluidisation and sedimentation data:
//   F_d = 1/2 C_d rho (pi (phi d)^2 / 4) eps^2 |u-v| (u-v) eps^-chi,
//   C_d = (0.63 + 4.8 / sqrt(Re))^2 (Dallavalle),  chi = 3.7 - 0.65 exp(-(1.5 - log10 Re)^2 / 2),
//   Re = eps rho |u-v| phi d / mu,
// so that beta / (1 - eps) = 0.75 C_d rho |u-v| eps^(2 - chi) / (phi d) (per grain volume).
// Ergun is a packed-bed law: a suspension at eps < 0.8 settles about 30 % slower under it
// than Richardson & Zaki's law (docs/physics.md 4b; V11); Di Felice holds both regimes.
// Sphericity phi enters as the effective diameter phi d (docs/physics.md 4; the paper studies
// phi = 1, 0.667, 0.333, 0.167). We evaluate beta / (1 - eps) in closed form, so a lone grain
// (eps = 1) gets the single-sphere drag 1/2 C_d rho (pi d^2/4) |u-v| (u-v) without 0/0.
#include <cmath>

#include "solver/core/Vec3.hpp"

namespace sabo::solver::coupling {

enum class DragCorrelation { ErgunWenYu, DiFelice };

struct DragInput {
    double porosity;    // eps in (0, 1]
    double diameter;    // grain d, m
    double sphericity;  // phi in (0, 1]
    double rhoFluid;    // kg/m^3
    double muFluid;     // Pa s, > 0
    DragCorrelation correlation = DragCorrelation::ErgunWenYu;
};

inline double brownLawlerCd(double re) {
    if (!(re > 0.0)) return 0.0;  // no slip, no drag (the force is C_d Re-regular: see below)
    return 24.0 / re * (1.0 + 0.150 * std::pow(re, 0.681)) + 0.407 / (1.0 + 8710.0 / re);
}

constexpr double ergunPorosityLimit = 0.8;

// beta / (1 - eps), kg/(m^3 s), for slip speed |u - v| = slip.
inline double dragCoefficientPerSolidFraction(const DragInput& in, double slip) {
    const double eps = in.porosity, de = in.sphericity * in.diameter;
    if (in.correlation == DragCorrelation::DiFelice) {
        const double re = eps * in.rhoFluid * slip * de / in.muFluid;
        // C_d rho slip = (0.63 sqrt(Re) + 4.8)^2 mu / (eps de): finite as slip -> 0, where chi -> 3.7.
        const double root = 0.63 * std::sqrt(re) + 4.8;
        const double cdRhoSlip = root * root * in.muFluid / (eps * de);
        const double chi = re > 0.0 ? 3.7 - 0.65 * std::exp(-0.5 * std::pow(1.5 - std::log10(re), 2)) : 3.7;
        return 0.75 * cdRhoSlip * std::pow(eps, 2.0 - chi) / de;
    }
    if (eps < ergunPorosityLimit)
        return 150.0 * (1.0 - eps) * in.muFluid / (eps * de * de) + 1.75 * in.rhoFluid * slip / de;
    const double re = eps * in.rhoFluid * slip * de / in.muFluid;
    // C_d rho slip = 24 mu/(eps de) (1 + 0.15 Re^0.681) + 0.407 rho slip/(1 + 8710/Re): finite as slip -> 0.
    const double cdRhoSlip = re > 0.0 ? brownLawlerCd(re) * in.rhoFluid * slip : 24.0 * in.muFluid / (eps * de);
    return 0.75 * cdRhoSlip * std::pow(eps, -1.65) / de;
}

// Drag force on a grain of volume `volume` (m^3), N.
inline Vec3 dragForce(const DragInput& in, double volume, const Vec3& fluidVelocity, const Vec3& grainVelocity) {
    const Vec3 slip = fluidVelocity - grainVelocity;
    return dragCoefficientPerSolidFraction(in, slip.norm()) * volume * slip;
}

}  // namespace sabo::solver::coupling
