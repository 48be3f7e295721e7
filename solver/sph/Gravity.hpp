#pragma once
// Body force: dv_i/dt += g (docs/physics.md section 2).
#include "solver/core/Vec3.hpp"

namespace sabo::solver::gravity {

inline Vec3 acceleration(const Vec3& g) { return g; }

}  // namespace sabo::solver::gravity
