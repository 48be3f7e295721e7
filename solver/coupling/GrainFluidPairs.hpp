#pragma once
// The SPH particles a within the coupling support 2 h_c of each DEM grain k (PHYSICS.md
// section 4), found once per coupling evaluation and shared by the sampling of the fluid at
// the grains (FluidAtGrains) and the reaction on the fluid (GrainFluidForces). Each pair
// carries its kernel value W_ka and gradient factor (dW/dr)/r, evaluated once.
// Before, the sampling walked the grid for each grain twice (sums, then the pressure
// gradient) and the reaction walked the grain grid from each of the 11,000 fluid particles
// again: at the Yohutagawa main resolution ~300 fluid particles per grain, 31% of a step.
// A grain's pairs are listed in the order CellGrid::forEachNear visits them (cell-sorted),
// with the same distance test, so sums over them equal a walk of the grid bit for bit; the
// candidates come from the grid's cell-sorted position copies (CellGrid::collectNear,
// branch-free), and the kernel values are evaluated vectorised over each block.
// The lists are kept per fixed block of grains (not per thread): the layout, and anything
// summed from it, does not depend on the thread count. Buffers are reused (no allocation
// once grown). No physics here.
#include <cstdint>
#include <vector>

#include "solver/core/Kernel.hpp"
#include "solver/neighbors/CellGrid.hpp"

namespace sabo::solver::coupling {

class GrainFluidPairs {
public:
    // Grain k's pairs: fluid index a[i], W[i] = W(|x_k - x_a|), gradFactor[i] = (dW/dr)/r,
    // so that grad_k W_ka = (x_k - x_a) gradFactor[i]; i in [0, count).
    struct Span {
        const std::uint32_t* a;
        const double* W;
        const double* gradFactor;
        std::uint32_t count;
    };

    // sphGrid: built on fluidX (any cell size); kernel: the coupling kernel (h_c).
    void build(const std::vector<Vec3>& fluidX, const CellGrid& sphGrid, const std::vector<Vec3>& grainX,
               const Kernel& kernel);

    std::size_t grains() const { return begin_.size(); }
    Span of(std::size_t k) const {
        const Block& b = blocks_[k / blockSize];
        const std::uint32_t i = begin_[k];
        return {b.a.data() + i, b.W.data() + i, b.gradFactor.data() + i, count_[k]};
    }
    std::size_t pairCount() const;

private:
    static constexpr std::size_t blockSize = 64;  // grains per block (and per OpenMP chunk)
    struct Block {
        std::vector<std::uint32_t> a;
        std::vector<double> W, gradFactor;
        std::vector<std::uint32_t> candidates;  // scratch of one grain's grid search
    };
    std::vector<Block> blocks_;
    std::vector<std::uint32_t> begin_, count_;  // per grain, within its block
};

}  // namespace sabo::solver::coupling
