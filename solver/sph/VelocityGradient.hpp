#pragma once
// SPH velocity gradient (docs/physics.md section 2), pair contribution:
//   L_i += (m_j/rho_j) (v_j - v_i) (x) grad_i W_ij,   L_ab = d v_a / d x_b
// and its split into strain rate D = (L + L^T)/2 and spin Omega = (L - L^T)/2.
#include "solver/core/Vec3.hpp"

namespace sabo::solver::velocity_gradient {

// The 9 entries, row-major (L_ab at [3a + b]), in plain doubles the vectorised pair
// loop can use.
struct Tensor9 {
    double e[9];
};
inline Tensor9 pair(double mj, double rhoj, const Xyz& vji, const Xyz& gradW) {
    const double vol = mj / rhoj;
    const double a[3] = {vol * vji.x, vol * vji.y, vol * vji.z}, g[3] = {gradW.x, gradW.y, gradW.z};
    Tensor9 t;
    for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c) t.e[3 * r + c] = a[r] * g[c];
    return t;
}

inline Sym3 strainRate(const Mat3& L) { return Sym3::fromMatrix(L); }
inline Mat3 spin(const Mat3& L) { return 0.5 * (L - L.transpose()); }

}  // namespace sabo::solver::velocity_gradient
