// Kernel properties (docs/physics.md section 2): unit integral, zero gradient sum on a full
// lattice, continuity at R = 1, dW/dr consistent with W, compact support 2h.
#include <catch2/catch.hpp>
#include <cmath>
#include <numbers>

#include "solver/core/Kernel.hpp"

using namespace sabo::solver;

namespace {
// Integral of W over its support by the midpoint rule in the radial coordinate.
double radialIntegral(const Kernel& k) {
    const int n = 20000;
    const double R = k.support(), dr = R / n;
    double sum = 0.0;
    for (int i = 0; i < n; ++i) {
        const double r = (i + 0.5) * dr;
        const double shell = k.dim() == 1 ? 2.0 : (k.dim() == 2 ? 2.0 * std::numbers::pi * r : 4.0 * std::numbers::pi * r * r);
        sum += k.W(r) * shell * dr;
    }
    return sum;
}
}  // namespace

TEST_CASE("kernel integrates to one in 1, 2 and 3 dimensions", "[kernel]") {
    for (auto type : {KernelType::CubicSpline, KernelType::WendlandC2})
        for (int dim = 1; dim <= 3; ++dim) {
            const Kernel k(type, dim, 0.37);
            INFO("type " << int(type) << " dim " << dim);
            CHECK(radialIntegral(k) == Approx(1.0).epsilon(1e-7));
        }
}

TEST_CASE("lattice sums: Shepard sum near 1 and gradient sum zero", "[kernel]") {
    const double L0 = 0.1;
    for (auto type : {KernelType::CubicSpline, KernelType::WendlandC2})
        for (int dim = 2; dim <= 3; ++dim) {
            const Kernel k(type, dim, 1.3 * L0);
            const int n = 4;
            double shepard = 0.0;
            Eigen::Vector3d grad = Eigen::Vector3d::Zero();
            const Eigen::Vector3d xi(0.013, 0.0, -0.021);  // off-lattice point: still a full lattice around it
            for (int a = -n; a <= n; ++a)
                for (int b = (dim == 3 ? -n : 0); b <= (dim == 3 ? n : 0); ++b)
                    for (int c = -n; c <= n; ++c) {
                        const Eigen::Vector3d xj(a * L0, b * L0, c * L0);
                        const Eigen::Vector3d d = xi - xj;
                        shepard += std::pow(L0, dim) * k.W(d.norm());
                        grad += std::pow(L0, dim) * k.gradW(d, d.norm());
                    }
            INFO("type " << int(type) << " dim " << dim << " Shepard " << shepard << " |grad| " << grad.norm());
            CHECK(shepard == Approx(1.0).epsilon(0.02));
            // Exactly zero for a lattice point by symmetry; off-lattice it is the
            // (small) discretisation error relative to the gradient scale 1/h.
            // Wendland C2 at h = 1.3 L0 is known to be the less lattice-consistent of the two
            // (Dehnen & Aly 2012, sec. 3): it needs the looser bound.
            CHECK(grad.norm() * k.h() < (type == KernelType::CubicSpline ? 0.02 : 0.06));
            Eigen::Vector3d gradOn = Eigen::Vector3d::Zero();
            for (int a = -n; a <= n; ++a)
                for (int c = -n; c <= n; ++c) {
                    const Eigen::Vector3d d(-a * L0, 0.0, -c * L0);
                    gradOn += k.gradW(d, d.norm());
                }
            CHECK(gradOn.norm() < 1e-9 * k.dWdr(k.h()) * -1.0);
        }
}

TEST_CASE("cubic spline is continuous at R = 1 with the documented values", "[kernel]") {
    for (int dim = 1; dim <= 3; ++dim) {
        const double h = 0.5;
        const Kernel k(KernelType::CubicSpline, dim, h);
        const double ad = k.W(0.0);  // W(0) = a_d
        const double eps = 1e-10;
        CHECK(k.W(h - eps) == Approx(0.25 * ad).epsilon(1e-8));
        CHECK(k.W(h + eps) == Approx(0.25 * ad).epsilon(1e-8));
        CHECK(k.dWdr(h - eps) == Approx(-0.75 * ad / h).epsilon(1e-8));
        CHECK(k.dWdr(h + eps) == Approx(-0.75 * ad / h).epsilon(1e-8));
    }
    const double h = 0.5;
    CHECK(Kernel(KernelType::CubicSpline, 2, h).W(0.0) == Approx(10.0 / (7.0 * std::numbers::pi * h * h)));
    CHECK(Kernel(KernelType::CubicSpline, 3, h).W(0.0) == Approx(1.0 / (std::numbers::pi * h * h * h)));
}

TEST_CASE("dW/dr is the derivative of W and both vanish at 2h", "[kernel]") {
    for (auto type : {KernelType::CubicSpline, KernelType::WendlandC2})
        for (int dim = 1; dim <= 3; ++dim) {
            const Kernel k(type, dim, 0.2);
            for (double r = 0.01; r < 0.4; r += 0.0137) {
                const double e = 1e-6;
                const double fd = (k.W(r + e) - k.W(r - e)) / (2 * e);
                CHECK(k.dWdr(r) == Approx(fd).epsilon(1e-5).margin(1e-6 * k.W(0.0) / k.h()));
            }
            CHECK(k.W(0.4) == 0.0);
            CHECK(k.dWdr(0.4) == 0.0);
            CHECK(k.W(0.4 - 1e-9) < 1e-12 * k.W(0.0) + 1e-20);
        }
}

TEST_CASE("kernel rejects a bad dimension or smoothing length", "[kernel]") {
    CHECK_THROWS_AS(Kernel(KernelType::CubicSpline, 4, 0.1), std::invalid_argument);
    CHECK_THROWS_AS(Kernel(KernelType::CubicSpline, 2, 0.0), std::invalid_argument);
}

TEST_CASE("gradient factor is dW/dr over r and vanishes at r = 0", "[kernel]") {
    // The neighbour lists store gradFactor; the pair passes form grad W = x_ij * factor.
    for (auto type : {KernelType::CubicSpline, KernelType::WendlandC2})
        for (int dim : {1, 2, 3}) {
            const Kernel k(type, dim, 0.1);
            CHECK(k.gradFactor(0.0) == 0.0);
            for (double r = 0.005; r < 0.25; r += 0.01) {
                CHECK(k.gradFactor(r) == Approx(k.dWdr(r) / r).epsilon(1e-14));
                const Vec3 x(0.6 * r, -0.8 * r, 0.0);
                CHECK((k.gradW(x, r) - x * (k.dWdr(r) / r)).norm() <= 1e-14 * std::abs(k.dWdr(r)));
            }
            CHECK(k.gradFactor(0.2) == 0.0);  // support ends at 2h
        }
}
