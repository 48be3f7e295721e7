#pragma once
// SPH velocity gradient (PHYSICS.md section 2), pair contribution:
//   L_i += (m_j/rho_j) (v_j - v_i) (x) grad_i W_ij,   L_ab = d v_a / d x_b
// and its split into strain rate D = (L + L^T)/2 and spin Omega = (L - L^T)/2.
#include "solver/core/Vec3.hpp"

namespace sabo::solver::velocity_gradient {

inline Mat3 pair(double mj, double rhoj, const Vec3& vji, const Vec3& gradW) {
    return (mj / rhoj) * (vji * gradW.transpose());
}

inline Sym3 strainRate(const Mat3& L) { return Sym3::fromMatrix(L); }
inline Mat3 spin(const Mat3& L) { return 0.5 * (L - L.transpose()); }

}  // namespace sabo::solver::velocity_gradient
