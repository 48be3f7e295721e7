#pragma once
// Small fixtures for the DEM tests: planar triangle walls and a single-grain stepper.
#include <cmath>
#include <string>

#include "solver/dem/DemStepper.hpp"
#include "solver/walls/TriangleSurface.hpp"

namespace sabo::test {

using solver::Vec3;

// A square of side 2 halfSize centred at `centre`, split into divisions^2 quads (two triangles
// each, so grains cross edges and vertices), lying in the plane spanned by unit vectors u, w;
// its normal u x w points to the grains' side.
inline solver::TriangleSurface planeSurface(const Vec3& centre, const Vec3& u, const Vec3& w, double halfSize,
                                            int divisions, const std::string& part = "plane") {
    solver::TriangleSurface s;
    const int n = divisions;
    for (int j = 0; j <= n; ++j)
        for (int i = 0; i <= n; ++i)
            s.nodes.push_back(centre + (-halfSize + 2.0 * halfSize * i / n) * u + (-halfSize + 2.0 * halfSize * j / n) * w);
    for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i) {
            const int k = j * (n + 1) + i;
            s.triangles.push_back({k, k + 1, k + n + 2});
            s.triangles.push_back({k, k + n + 2, k + n + 1});
            s.part.insert(s.part.end(), {0, 0});
        }
    s.partNames = {part};
    return s;
}

// Horizontal floor z = 0 (normal +z).
inline solver::TriangleSurface floorSurface(double halfSize, int divisions, const std::string& part = "floor") {
    return planeSurface(Vec3::Zero(), Vec3::UnitX(), Vec3::UnitY(), halfSize, divisions, part);
}

inline double kineticEnergy(const solver::dem::Grains& g) {
    double e = 0.0;
    for (std::size_t i = 0; i < g.size(); ++i) e += 0.5 * g.m[i] * g.v[i].squaredNorm() + 0.5 * g.inertia[i] * g.w[i].squaredNorm();
    return e;
}

inline Vec3 momentum(const solver::dem::Grains& g) {
    Vec3 p = Vec3::Zero();
    for (std::size_t i = 0; i < g.size(); ++i) p += g.m[i] * g.v[i];
    return p;
}

}  // namespace sabo::test
