#pragma once
// Grain blocks: spheres on a simple cubic lattice inside a box, radii drawn uniformly from
// [radiusMin, radiusMax] (a narrow spread keeps heaps from crystallising), each centre
// jittered by up to `jitter` m (deterministic in `seed`). The lattice spacing must exceed
// 2 radiusMax + 2 jitter so no two grains overlap at the start.
#include <cstdint>
#include <string>

#include "solver/dem/Grains.hpp"

namespace sabo::solver::dem {

struct LatticeBlock {
    Vec3 lo, hi;             // box, m
    double spacing;          // lattice spacing, m
    double radiusMin, radiusMax;
    double density;          // kg/m^3
    int material = 0;
    double jitter = 0.0;     // m
    std::uint64_t seed = 1;
};

// Appends the block's grains (at rest); returns how many. Throws sabo::InputError on a bad block.
std::size_t fillLattice(Grains& grains, const LatticeBlock& block, const std::string& where = "grain block");

}  // namespace sabo::solver::dem
