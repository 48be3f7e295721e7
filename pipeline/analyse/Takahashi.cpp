#include "pipeline/analyse/Takahashi.hpp"

#include <fmt/format.h>

#include <cmath>
#include <stdexcept>

namespace sabo::analysis {

namespace {
double cap(const TakahashiParams& p) { return p.capFraction * p.packedConcentration; }
}  // namespace

void validate(const TakahashiParams& p) {
    auto fail = [](const char* name, double v, const char* expected) {
        throw std::invalid_argument(fmt::format("Takahashi: {} = {} must be {}", name, v, expected));
    };
    if (!(p.fluidDensity > 0)) fail("fluid density", p.fluidDensity, "> 0 kg/m3");
    if (!(p.grainDensity > p.fluidDensity)) fail("grain density", p.grainDensity, "greater than the fluid density");
    if (!(p.frictionAngleDeg > 0 && p.frictionAngleDeg < 90)) fail("friction angle", p.frictionAngleDeg, "in (0, 90) degrees");
    if (!(p.packedConcentration > 0 && p.packedConcentration < 1)) fail("C*", p.packedConcentration, "in (0, 1)");
    if (!(p.capFraction > 0 && p.capFraction <= 1)) fail("cap fraction", p.capFraction, "in (0, 1]");
}

double equilibriumConcentration(double tanTheta, const TakahashiParams& p) {
    validate(p);
    if (!(tanTheta > 0)) return 0;
    const double tanPhi = std::tan(p.frictionAngleDeg * M_PI / 180);
    if (tanTheta >= tanPhi) return cap(p);
    const double c = p.fluidDensity * tanTheta / ((p.grainDensity - p.fluidDensity) * (tanPhi - tanTheta));
    return std::min(c, cap(p));
}

Inversion invert(const std::vector<ZoneDeposit>& deposits, const TakahashiParams& p) {
    validate(p);
    Inversion out;
    for (const auto& d : deposits) {
        ZoneInversion z;
        z.zone = d.zone;
        z.bedSlope = d.bedSlope;
        z.concentration = equilibriumConcentration(d.bedSlope, p);
        z.capped = z.concentration >= cap(p);
        z.depositedVolume = d.depositedVolume;
        z.solidVolume = z.concentration * d.depositedVolume;
        out.entrainedSolidVolume += z.solidVolume;
        out.zones.push_back(z);
    }
    return out;
}

}  // namespace sabo::analysis
