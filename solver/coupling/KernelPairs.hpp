#pragma once
// The particles j within a kernel's support 2h of each of a set of points k, found once and
// kept with the kernel value W_kj and gradient factor (dW/dr)/r of each pair. The SPH-DEM
// coupling (docs/physics.md section 4) uses two per step: the SPH particles around each grain
// (within 2 h_c: the fluid sampling, FluidAtGrains, and the reaction on the fluid,
// GrainFluidForces, share it) and the grains around each grain (the porosity sum).
// Without them the sampling walks the grid for each grain twice (sums, then the pressure
// gradient) and the reaction walks the grain grid from each fluid particle again: with
// hundreds of fluid particles per grain, a large share of a step.
// A point's pairs are listed in the order CellGrid::forEachNear visits them (cell-sorted),
// with the same distance test, so sums over them equal a walk of the grid bit for bit; the
// candidates come from the grid's cell-sorted position copies (CellGrid::collectNear,
// branch-free), and the kernel values are evaluated vectorised over each block.
// The lists are kept per fixed block of points (not per thread): the layout, and anything
// summed from it, does not depend on the thread count. Buffers are reused (no allocation
// once grown). No physics here.
#include <cstdint>
#include <vector>

#include "solver/core/Kernel.hpp"
#include "solver/neighbors/CellGrid.hpp"

namespace sabo::solver::coupling {

class KernelPairs {
public:
    // Point k's pairs: particle index j[i], W[i] = W(|p_k - x_j|), gradFactor[i] = (dW/dr)/r
    // (so that grad_k W = (p_k - x_j) gradFactor[i]; 0 unless built with gradients), i < count.
    struct Span {
        const std::uint32_t* j;
        const double* W;
        const double* gradFactor;
        std::uint32_t count;
    };

    // The particles x (grid: built on x, any cell size) within kernel.support() of each of
    // the points p. gradients: also store the gradient factors.
    void build(const std::vector<Vec3>& x, const CellGrid& grid, const std::vector<Vec3>& p, const Kernel& kernel,
               bool gradients);

    std::size_t points() const { return begin_.size(); }
    Span of(std::size_t k) const {
        const Block& b = blocks_[k / blockSize];
        const std::uint32_t i = begin_[k];
        return {b.j.data() + i, b.W.data() + i, b.withGradients ? b.gradFactor.data() + i : nullptr, count_[k]};
    }
    std::size_t pairCount() const;

private:
    static constexpr std::size_t blockSize = 64;  // points per block (and per OpenMP chunk)
    struct Block {
        std::size_t pairs = 0;  // in use of j, W (and gradFactor), which keep their size
        bool withGradients = false;
        std::vector<std::uint32_t> j;
        std::vector<double> W, gradFactor;
        std::vector<std::uint32_t> candidates;  // scratch of one point's grid search
    };
    std::vector<Block> blocks_;
    std::vector<std::uint32_t> begin_, count_;  // per point, within its block
};

}  // namespace sabo::solver::coupling
