#pragma once
// Takahashi's equilibrium sediment concentration of a debris flow on a bed of slope
// theta (Takahashi 1978/1991; docs/physics.md section 8):
//   C = rho_w tan(theta) / ((sigma - rho_w) (tan(phi) - tan(theta))),  capped at 0.9 C*.
// It inverts deposited volumes into the solid volume a flow must have entrained.
#include <string>
#include <vector>

namespace sabo::analysis {

struct TakahashiParams {
    double fluidDensity = 1000;     // rho_w, kg/m3
    double grainDensity = 2650;     // sigma, kg/m3
    double frictionAngleDeg = 31;   // phi, internal friction angle of the bed, degrees
    double packedConcentration = 0.6;  // C*, solid fraction of the settled bed
    double capFraction = 0.9;       // C is capped at capFraction * C*
};

// Throws std::invalid_argument naming the parameter when a value is out of range
// (densities > 0, sigma > rho_w, 0 < phi < 90 degrees, 0 < C* < 1, 0 < cap <= 1).
void validate(const TakahashiParams& p);

// C for a bed slope tan(theta) >= 0. At tan(theta) >= tan(phi) the formula has no
// finite value (the bed itself would slide): the cap applies, as it does wherever
// the formula exceeds it. Negative slopes (adverse beds) carry no sediment: 0.
double equilibriumConcentration(double tanTheta, const TakahashiParams& p);

struct ZoneInversion {
    std::string zone;
    double bedSlope = 0;         // tan(theta)
    double concentration = 0;    // C
    bool capped = false;
    double depositedVolume = 0;  // m3, debris-flow volume deposited in the zone
    double solidVolume = 0;      // m3, C x depositedVolume
};

struct Inversion {
    std::vector<ZoneInversion> zones;
    double entrainedSolidVolume = 0;  // m3, sum over zones
};

struct ZoneDeposit {
    std::string zone;
    double bedSlope;         // tan(theta)
    double depositedVolume;  // m3
};

Inversion invert(const std::vector<ZoneDeposit>& deposits, const TakahashiParams& p);

}  // namespace sabo::analysis
