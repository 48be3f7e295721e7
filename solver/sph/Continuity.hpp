#pragma once
// SPH continuity equation (Monaghan 1992; docs/physics.md section 2), pair contribution:
//   d rho_i/dt += m_j (v_i - v_j) . grad_i W_ij
#include "solver/core/Vec3.hpp"

namespace sabo::solver::continuity {

inline double pair(double mj, const Xyz& vij, const Xyz& gradW) { return mj * vij.dot(gradW); }

}  // namespace sabo::solver::continuity
