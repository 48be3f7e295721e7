#pragma once
// Linear spring-dashpot normal contact (Cundall & Strack 1979; docs/physics.md section 3).
//   F_n on k = -(K_n delta_n + eta_n v_cn) n,  n from k to l, v_cn = v_c . n (> 0 approaching)
//   K_n, LS-DYNA style (*CONTROL_DISCRETE_ELEMENT): NORMK K_k R_k K_l R_l / (K_k R_k + K_l R_l),
//        K = bulk modulus; NORMK < 0 gives K_n = |NORMK| N/m directly.
//   eta = 2 zeta sqrt(m_eff K), zeta the fraction of critical damping (NDAMP).
// The force is not clipped at zero: the dashpot pulls slightly at the end of a contact,
// which is what makes e = exp(-zeta pi / sqrt(1 - zeta^2)) exact for this model
// (Schwager & Poeschel 2007 discuss the clipped variant).
#include <cmath>
#include <numbers>

namespace sabo::solver::dem {

// a = K R per grain; written symmetric in (k, l) so both sides of a pair get equal bits.
inline double normalStiffness(double normk, double bulkK, double radiusK, double bulkL, double radiusL) {
    if (normk < 0.0) return -normk;
    const double ak = bulkK * radiusK, al = bulkL * radiusL;
    return normk * (ak * al) / (ak + al);
}

inline double effectiveMass(double mk, double ml) { return (mk * ml) / (mk + ml); }

inline double dampingCoefficient(double zeta, double mEff, double stiffness) {
    return 2.0 * zeta * std::sqrt(mEff * stiffness);
}

// Magnitude of the normal force along -n on k (positive = repulsive).
inline double normalForce(double stiffness, double eta, double overlap, double vn) {
    return stiffness * overlap + eta * vn;
}

// Analytic restitution and contact duration of the linear dashpot.
inline double restitutionCoefficient(double zeta) {
    return std::exp(-zeta * std::numbers::pi / std::sqrt(1.0 - zeta * zeta));
}
inline double contactDuration(double stiffness, double mEff, double zeta) {
    return std::numbers::pi / (std::sqrt(stiffness / mEff) * std::sqrt(1.0 - zeta * zeta));
}

}  // namespace sabo::solver::dem
