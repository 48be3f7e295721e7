#pragma once
// SPH smoothing kernels with support 2h (docs/physics.md section 2).
//   Cubic spline (Monaghan & Lattanzio 1985, "M4"):
//     W = a_d (1 - 1.5R^2 + 0.75R^3) for R < 1, a_d 0.25 (2 - R)^3 for 1 <= R < 2,
//     a_d = 2/(3h), 10/(7 pi h^2), 1/(pi h^3) in 1, 2, 3 dimensions.
//   Wendland C2 (Wendland 1995; Dehnen & Aly 2012, table 1), written on q = r/h in [0, 2):
//     W = a_d (1 - q/2)^4 (2q + 1),  a_d = 7/(4 pi h^2) (2D), 21/(16 pi h^3) (3D).
//     (dimension 1 uses the 1D C2 form (1 - q/2)^3 (1.5q + 1) with a_1 = 5/(8h)).
#include <numbers>

#include "solver/core/Vec3.hpp"

namespace sabo::solver {

enum class KernelType { CubicSpline, WendlandC2 };

class Kernel {
public:
    // dim in {1, 2, 3}; h > 0 smoothing length in m. Throws std::invalid_argument otherwise.
    Kernel(KernelType type, int dim, double h);

    KernelType type() const { return type_; }
    int dim() const { return dim_; }
    double h() const { return h_; }
    double support() const { return 2.0 * h_; }

    // Pieces are selected, not branched to, so that loops over pairs vectorise (the type
    // and dimension tests are loop-invariant and get hoisted).
    double W(double r) const {
        const double q = r * invH_;
        double w;
        if (type_ == KernelType::CubicSpline) {
            const double t = 2.0 - q;
            w = q < 1.0 ? norm_ * (1.0 - 1.5 * q * q + 0.75 * q * q * q) : norm_ * 0.25 * t * t * t;
        } else {
            const double t = 1.0 - 0.5 * q;
            w = dim_ == 1 ? norm_ * t * t * t * (1.5 * q + 1.0) : norm_ * t * t * t * t * (2.0 * q + 1.0);
        }
        return q < 2.0 ? w : 0.0;
    }

    double dWdr(double r) const {
        const double q = r * invH_;
        const double f = norm_ * invH_;
        double d;
        if (type_ == KernelType::CubicSpline) {
            const double t = 2.0 - q;
            d = q < 1.0 ? -3.0 * q + 2.25 * q * q : -0.75 * t * t;
        } else {
            const double t = 1.0 - 0.5 * q;
            d = dim_ == 1 ? -3.0 * q * t * t  // d/dq of (1-q/2)^3 (1.5q+1)
                          : -5.0 * q * t * t * t;
        }
        return q < 2.0 ? f * d : 0.0;
    }

    // (dW/dr) / r, so that grad_i W = xij * gradFactor(r); 0 at r = 0 (the gradient of a
    // particle on itself, or of two coincident ones, vanishes by symmetry).
    // (dW/dr vanishes at r = 0; dividing by 1 there keeps the division unconditional.)
    double gradFactor(double r) const { return dWdr(r) / (r > 0.0 ? r : 1.0); }

    // grad_i W(x_i - x_j) for xij = x_i - x_j at distance r = |xij| (0 at r = 0).
    Vec3 gradW(const Vec3& xij, double r) const { return xij * gradFactor(r); }

private:
    KernelType type_;
    int dim_;
    double h_, invH_, norm_;
};

}  // namespace sabo::solver
