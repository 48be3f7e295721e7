#include "terrain/Derivatives.hpp"

#include <cmath>
#include <numbers>

namespace sabo {

Heightfield slopeDegrees(const Heightfield& dem) {
    Heightfield out(dem.grid(), dem.crs());
#pragma omp parallel for schedule(static)
    for (int j = 0; j < dem.ny(); ++j)
        for (int i = 0; i < dem.nx(); ++i)
            if (auto g = dem.gradient(i, j))
                out.at(i, j) = static_cast<float>(std::atan(norm(*g)) * 180.0 / std::numbers::pi);
    return out;
}

Heightfield hillshade(const Heightfield& dem, double azimuthDeg, double altitudeDeg) {
    constexpr double deg = std::numbers::pi / 180.0;
    const double zenith = (90.0 - altitudeDeg) * deg;
    // Compass azimuth (clockwise from north) of the light, as a math angle from +x.
    const double lightAngle = (90.0 - azimuthDeg) * deg;
    Heightfield out(dem.grid(), dem.crs());
#pragma omp parallel for schedule(static)
    for (int j = 0; j < dem.ny(); ++j)
        for (int i = 0; i < dem.nx(); ++i) {
            auto g = dem.gradient(i, j);
            if (!g) continue;
            const double slope = std::atan(norm(*g));
            // Downslope direction is -grad; the surface faces that way.
            const double aspect = std::atan2(-g->y, -g->x);
            double s = std::cos(zenith) * std::cos(slope) +
                       std::sin(zenith) * std::sin(slope) * std::cos(lightAngle - aspect);
            out.at(i, j) = static_cast<float>(1.0 + 254.0 * std::max(0.0, s));
        }
    return out;
}

}  // namespace sabo
