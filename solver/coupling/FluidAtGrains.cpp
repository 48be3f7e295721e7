#include "solver/coupling/FluidAtGrains.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <Eigen/Dense>

#include "solver/core/MulAdd.hpp"
#include "solver/dem/GrainLoop.hpp"

namespace sabo::solver::coupling {

// The porosity sum takes mulAdd (core/MulAdd.hpp): one rounding per term where the CPU has
// FMA, as GCC compiled the grid walk this loop replaced; in this tight loop its FMA-chain
// tuning for Zen (-mtune) splits the chain into a multiply and an add instead, which changes
// the last bit of many porosities. Explicit, the results stay those of before.

std::optional<PressureGradient> pressureGradientNamed(std::string_view name) {
    if (name == "shepard_difference") return PressureGradient::ShepardDifference;
    if (name == "linear_fit") return PressureGradient::LinearFit;
    if (name == "gated_fit") return PressureGradient::GatedFit;
    return std::nullopt;
}

void sampleFluidAtGrains(const Particles& fluid, const KernelPairs& pairs, const dem::Grains& grains,
                         const KernelPairs& grainPairs, const Kernel& kernel, const std::vector<double>& muOfMaterial,
                         const SamplingParams& params, FluidAtGrains& out, const std::vector<double>* fluidRho) {
    const std::vector<double>& rhoA = fluidRho ? *fluidRho : fluid.rho;
    const std::size_t n = grains.size();
    for (auto* f : {&out.shepard, &out.porosity, &out.rho, &out.mu, &out.pressure}) f->assign(n, 0.0);
    out.velocity.assign(n, Vec3::Zero());
    out.gradP.assign(n, Vec3::Zero());
    out.divStress.assign(n, Vec3::Zero());
    // The locally averaged coupling: the intrinsic density rho_a / eps_a at the grain (arrays
    // filled field by field may lack eps).
    const double* epsA = fluid.eps.size() == fluid.size() ? fluid.eps.data() : nullptr;
    const bool fromFluid = params.porosity_from_fluid && epsA;
    const bool linearFit = params.pressure_gradient == PressureGradient::LinearFit;
    // Each SPH particle is a neighbour of many grains (tens at a terrain case's resolution).
    std::vector<double>& volume = out.fluidVolume;
    volume.resize(fluid.size());
    forEachParticle(fluid.size(), [&](std::size_t a) { volume[a] = fluid.m[a] / rhoA[a]; });
    // Porous (the locally averaged coupling): its extra sums in a copy of the loop of their own,
    // so that the other model's loop compiles as it did without them (the same bits).
    auto sampleGrain = [&]<bool Porous>(std::size_t k) {
        const Vec3& xk = grains.x[k];
        double solid = 0.0;
        const KernelPairs::Span grainsNear = grainPairs.of(k);
        for (std::uint32_t i = 0; i < grainsNear.count; ++i)
            solid = mulAdd(dem::sphereVolume(grains.radius[grainsNear.j[i]]), grainsNear.W[i], solid);
        out.porosity[k] = std::clamp(1.0 - solid, params.porosity_min, 1.0);

        const KernelPairs::Span near = pairs.of(k);
        double s = 0.0, rho = 0.0, mu = 0.0, p = 0.0, e = 0.0;
        Vec3 u = Vec3::Zero();
        Eigen::Matrix4d A = Eigen::Matrix4d::Zero();  // linear fit: sum V W [1 dx][1 dx]^T
        Eigen::Vector4d b = Eigen::Vector4d::Zero();
        for (std::uint32_t i = 0; i < near.count; ++i) {
            const std::uint32_t a = near.j[i];
            const double w = volume[a] * near.W[i];
            s += w;
            if constexpr (Porous) {
                rho += w * (rhoA[a] / epsA[a]);
                if (fromFluid) e += w * epsA[a];
            } else {
                rho += w * rhoA[a];
            }
            mu += w * muOfMaterial[fluid.material[a]];
            p += w * fluid.p[a];
            u += w * fluid.v[a];
            if (linearFit) {
                const Vec3 d = xk - fluid.x[a];
                const Eigen::Vector4d e(1.0, -d.x(), -d.y(), -d.z());  // [1, x_a - x_k]
                A += w * e * e.transpose();
                b += w * fluid.p[a] * e;
            }
        }
        out.shepard[k] = s;
        if (!(s > 0.0)) return;  // dry grain
        out.rho[k] = rho / s;
        out.mu[k] = mu / s;
        out.pressure[k] = p / s;
        out.velocity[k] = u / s;
        if constexpr (Porous) {
            if (fromFluid) out.porosity[k] = std::clamp(e / s, params.porosity_min, 1.0);
        }
        if (Porous && params.stress_divergence) {
            Sym3 mean;
            for (std::uint32_t i = 0; i < near.count; ++i)
                mean = mean + fluid.s[near.j[i]] * (volume[near.j[i]] * near.W[i] / s);
            Vec3 div = Vec3::Zero();
            for (std::uint32_t i = 0; i < near.count; ++i) {
                const std::uint32_t a = near.j[i];
                div += (fluid.s[a] + mean * -1.0) * ((xk - fluid.x[a]) * (volume[a] * near.gradFactor[i]));
            }
            out.divStress[k] = div;
        }
        if (linearFit) {
            if (kernel.dim() == 2) A(2, 2) += 1.0;  // plane runs in x-z: the y slope is 0 by construction
            const Eigen::FullPivLU<Eigen::Matrix4d> lu(A);
            if (lu.rank() == 4) {
                const Eigen::Vector4d c = lu.solve(b);
                out.gradP[k] = Vec3(c(1), c(2), c(3));
                return;
            }
            // Too few fluid neighbours to fit a plane: fall back to the plain form.
        }
        const double pk = out.pressure[k];
        if (params.pressure_gradient == PressureGradient::GatedFit && s >= kFitShepard) {
            Vec3 mean = Vec3::Zero(), pd = Vec3::Zero();
            Eigen::Matrix3d dd = Eigen::Matrix3d::Zero();
            for (std::uint32_t i = 0; i < near.count; ++i) {
                const std::uint32_t a = near.j[i];
                const double w = volume[a] * near.W[i] / s;
                const Vec3 d = fluid.x[a] - xk;
                mean += w * d;
                pd += w * fluid.p[a] * d;
                dd += w * (d * d.transpose());
            }
            Eigen::Matrix3d C = dd - mean * mean.transpose();
            if (kernel.dim() == 2) C(1, 1) = std::max(C(0, 0), C(2, 2));  // plane runs: no y spread
            const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(C);
            const double least = eig.eigenvalues().minCoeff(), largest = eig.eigenvalues().maxCoeff();
            if (largest > 0.0 && least >= kFitSpan * largest) {
                const Eigen::Vector3d r = pd - pk * mean;
                out.gradP[k] = eig.eigenvectors() * eig.eigenvalues().cwiseInverse().asDiagonal() *
                               (eig.eigenvectors().transpose() * r);
                return;
            }
        }
        Vec3 g = Vec3::Zero();
        for (std::uint32_t i = 0; i < near.count; ++i) {
            const std::uint32_t a = near.j[i];
            g += volume[a] * (fluid.p[a] - pk) * ((xk - fluid.x[a]) * near.gradFactor[i]);
        }
        out.gradP[k] = g;
    };
    if (epsA && (params.porosity_from_fluid || params.stress_divergence))
        dem::forEachGrain(n, [&](std::size_t k) { sampleGrain.template operator()<true>(k); });
    else
        dem::forEachGrain(n, [&](std::size_t k) { sampleGrain.template operator()<false>(k); });
}

void sampleFluidAtGrains(const Particles& fluid, const CellGrid& sphGrid, const dem::Grains& grains,
                         const CellGrid& grainGrid, const Kernel& kernel, const std::vector<double>& muOfMaterial,
                         const SamplingParams& params, FluidAtGrains& out) {
    KernelPairs pairs, grainPairs;
    pairs.build(fluid.x, sphGrid, grains.x, kernel, true);
    grainPairs.build(grains.x, grainGrid, grains.x, kernel, false);
    sampleFluidAtGrains(fluid, pairs, grains, grainPairs, kernel, muOfMaterial, params, out);
}

}  // namespace sabo::solver::coupling
