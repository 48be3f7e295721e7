#include "solver/coupling/GrainFluidPairs.hpp"

#include <algorithm>
#include <cmath>

#include "solver/dem/GrainLoop.hpp"

namespace sabo::solver::coupling {

namespace {
// r^2 in, W(r) out, and (dW/dr)/r, for n pairs, vectorised (a function of its own: inside the
// OpenMP region GCC does not vectorise it).
void storeKernelValues(const Kernel& kernel, double* r2ToW, double* gradFactor, std::uint32_t n) {
#pragma omp simd
    for (std::uint32_t i = 0; i < n; ++i) {
        const double r = std::sqrt(r2ToW[i]);
        r2ToW[i] = kernel.W(r);
        gradFactor[i] = kernel.gradFactor(r);
    }
}

// collectNear's distances are fused multiply-adds, forEachNear's are not: candidates are
// collected within a radius larger by far more than their difference (a few ulps), then
// kept by forEachNear's own test, so the pairs are exactly those of a grid walk.
constexpr double collectMargin = 1e-12;
}  // namespace

void GrainFluidPairs::build(const std::vector<Vec3>& fluidX, const CellGrid& sphGrid,
                            const std::vector<Vec3>& grainX, const Kernel& kernel) {
    const std::size_t n = grainX.size(), blocks = (n + blockSize - 1) / blockSize;
    if (blocks_.size() < blocks) blocks_.resize(blocks);
    begin_.resize(n);
    count_.resize(n);
    const double support = kernel.support(), r2max = support * support;
    const auto count = static_cast<std::int64_t>(blocks);
#pragma omp parallel for schedule(dynamic, 1) if (std::int64_t(n) >= dem::minParallelGrains)
    for (std::int64_t b = 0; b < count; ++b) {
        Block& B = blocks_[std::size_t(b)];
        B.a.clear();
        B.W.clear();
        if (B.candidates.empty()) B.candidates.resize(1024);
        const std::size_t last = std::min(n, std::size_t(b + 1) * blockSize);
        for (std::size_t k = std::size_t(b) * blockSize; k < last; ++k) {
            const Vec3& xk = grainX[k];
            std::uint32_t c;
            while ((c = sphGrid.collectNear(xk, support * (1.0 + collectMargin), B.candidates.data(),
                                            std::uint32_t(B.candidates.size() - 1))) > B.candidates.size())
                B.candidates.resize(std::size_t(c) + c / 4 + 1);  // overflowed: grow and redo (rare)
            begin_[k] = std::uint32_t(B.a.size());
            for (std::uint32_t i = 0; i < c; ++i) {  // CellGrid::forEachNear's test
                const std::uint32_t a = B.candidates[i];
                const Vec3 d = xk - fluidX[a];
                const double r2 = d.squaredNorm();
                if (r2 < r2max) {
                    B.a.push_back(a);
                    B.W.push_back(r2);
                }
            }
            count_[k] = std::uint32_t(B.a.size()) - begin_[k];
        }
        B.gradFactor.resize(B.a.size());
        storeKernelValues(kernel, B.W.data(), B.gradFactor.data(), std::uint32_t(B.a.size()));
    }
}

std::size_t GrainFluidPairs::pairCount() const {
    std::size_t c = 0;
    for (const std::uint32_t k : count_) c += k;
    return c;
}

}  // namespace sabo::solver::coupling
