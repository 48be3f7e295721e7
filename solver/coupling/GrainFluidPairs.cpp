#include "solver/coupling/GrainFluidPairs.hpp"

#include <cmath>

#include "solver/dem/GrainLoop.hpp"

namespace sabo::solver::coupling {

void GrainFluidPairs::build(const std::vector<Vec3>& fluidX, const CellGrid& sphGrid,
                            const std::vector<Vec3>& grainX, const Kernel& kernel) {
    const std::size_t n = grainX.size(), blocks = (n + blockSize - 1) / blockSize;
    if (blocks_.size() < blocks) blocks_.resize(blocks);
    begin_.resize(n);
    count_.resize(n);
    const double support = kernel.support();
    const auto count = static_cast<std::int64_t>(blocks);
#pragma omp parallel for schedule(dynamic, 1) if (std::int64_t(n) >= dem::minParallelGrains)
    for (std::int64_t b = 0; b < count; ++b) {
        Block& B = blocks_[std::size_t(b)];
        B.a.clear();
        B.W.clear();
        B.gradFactor.clear();
        const std::size_t last = std::min(n, std::size_t(b + 1) * blockSize);
        for (std::size_t k = std::size_t(b) * blockSize; k < last; ++k) {
            begin_[k] = std::uint32_t(B.a.size());
            sphGrid.forEachNear(fluidX, grainX[k], support, [&](std::uint32_t a, const Vec3&, double r2) {
                const double r = std::sqrt(r2);
                B.a.push_back(a);
                B.W.push_back(kernel.W(r));
                B.gradFactor.push_back(kernel.gradFactor(r));
            });
            count_[k] = std::uint32_t(B.a.size()) - begin_[k];
        }
    }
}

std::size_t GrainFluidPairs::pairCount() const {
    std::size_t c = 0;
    for (const std::uint32_t k : count_) c += k;
    return c;
}

}  // namespace sabo::solver::coupling
