#include "solver/coupling/KernelPairs.hpp"

#include <algorithm>
#include <cmath>

#include "solver/dem/GrainLoop.hpp"

namespace sabo::solver::coupling {

namespace {
// r^2 in, W(r) out, and (dW/dr)/r if wanted, for n pairs, vectorised: a function of its own
// (inside the OpenMP region GCC does not vectorise it), one loop per kernel type and
// variant (GCC does not vectorise a select on a loop-invariant test).
[[gnu::noinline]] void storeKernelValues(const Kernel& shared, double* r2ToW, double* gradFactor, std::uint32_t n) {
    const Kernel kernel = shared;  // a local copy: its fields are loop-invariant (not aliased by the stores)
    auto loop = [&](auto withGradient) {
#pragma omp simd
        for (std::uint32_t i = 0; i < n; ++i) {
            const double r = std::sqrt(r2ToW[i]);
            r2ToW[i] = kernel.W(r);
            if constexpr (decltype(withGradient)::value) gradFactor[i] = kernel.gradFactor(r);
        }
    };
    auto dispatch = [&](auto withGradient) {
        if (kernel.type() == KernelType::CubicSpline)
            loop(withGradient);
        else if (kernel.dim() == 1)
            loop(withGradient);
        else
            loop(withGradient);
    };
    if (gradFactor)
        dispatch(std::true_type{});
    else
        dispatch(std::false_type{});
}

// collectNear's distances are fused multiply-adds, forEachNear's are not: candidates are
// collected within a radius larger by far more than their difference (a few ulps), then
// kept by forEachNear's own test, so the pairs are exactly those of a grid walk.
constexpr double collectMargin = 1e-12;
}  // namespace

void KernelPairs::build(const std::vector<Vec3>& x, const CellGrid& grid, const std::vector<Vec3>& p,
                        const Kernel& kernel, bool gradients) {
    const std::size_t n = p.size(), blocks = (n + blockSize - 1) / blockSize;
    if (blocks_.size() < blocks) blocks_.resize(blocks);
    begin_.resize(n);
    count_.resize(n);
    const double support = kernel.support(), r2max = support * support;
    const auto count = static_cast<std::int64_t>(blocks);
#pragma omp parallel for schedule(dynamic, 1) if (std::int64_t(n) >= dem::minParallelGrains)
    for (std::int64_t b = 0; b < count; ++b) {
        Block& B = blocks_[std::size_t(b)];
        B.pairs = 0;
        B.withGradients = gradients;
        if (B.candidates.empty()) B.candidates.resize(1024);
        const std::size_t last = std::min(n, std::size_t(b + 1) * blockSize);
        for (std::size_t k = std::size_t(b) * blockSize; k < last; ++k) {
            const Vec3& pk = p[k];
            std::uint32_t c;
            while ((c = grid.collectNear(pk, support * (1.0 + collectMargin), B.candidates.data(),
                                         std::uint32_t(B.candidates.size() - 1))) > B.candidates.size())
                B.candidates.resize(std::size_t(c) + c / 4 + 1);  // overflowed: grow and redo (rare)
            if (B.j.size() < B.pairs + c) {  // room for every candidate (grows, never shrinks)
                B.j.resize(2 * (B.pairs + c));
                B.W.resize(B.j.size());
            }
            begin_[k] = std::uint32_t(B.pairs);
            // CellGrid::forEachNear's test, branch-free: every candidate is written, those within
            // reach are kept (a branch mispredicted on a third of them).
            std::uint32_t* js = B.j.data();
            double* r2s = B.W.data();
            std::size_t kept = B.pairs;
            for (std::uint32_t i = 0; i < c; ++i) {
                const std::uint32_t j = B.candidates[i];
                const Vec3 d = pk - x[j];
                const double r2 = d.squaredNorm();
                js[kept] = j;
                r2s[kept] = r2;
                kept += r2 < r2max ? 1 : 0;
            }
            count_[k] = std::uint32_t(kept - B.pairs);
            B.pairs = kept;
        }
        if (gradients && B.gradFactor.size() < B.pairs) B.gradFactor.resize(B.j.size());
        storeKernelValues(kernel, B.W.data(), gradients ? B.gradFactor.data() : nullptr, std::uint32_t(B.pairs));
    }
}

std::size_t KernelPairs::pairCount() const {
    std::size_t c = 0;
    for (const std::uint32_t k : count_) c += k;
    return c;
}

}  // namespace sabo::solver::coupling
