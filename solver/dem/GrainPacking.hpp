#pragma once
// Grain blocks of a case file: a box filled at a target porosity with radii from a size
// distribution, either on a simple cubic lattice (spacing from the porosity) or by random
// sequential addition (non-overlapping spheres placed at random until the solid volume
// reaches (1 - porosity) x the box volume). Deterministic in `seed`.
#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include "solver/dem/Grains.hpp"

namespace sabo::solver::dem {

// Either one radius (radii = {r}), a uniform spread [radiusMin, radiusMax] (radii empty), or
// classes radii[i] with volume (mass) fractions[i] (a grading curve; fractions sum to 1).
struct SizeDistribution {
    std::vector<double> radii, fractions;  // m, -
    double radiusMin = 0.0, radiusMax = 0.0;  // m, uniform in radius when radii is empty

    void validate(const std::string& where) const;  // throws sabo::InputError
    double sample(std::mt19937_64& rng) const;
    double largest() const;
    double meanVolume() const;  // m^3, expected volume of one grain
};

enum class Packing { Lattice, Random };

struct PackedBlock {
    Vec3 lo, hi;         // box, m; grains lie wholly inside
    Packing packing = Packing::Lattice;
    double porosity = 0.5;  // target void fraction of the box, (0, 1)
    SizeDistribution sizes;
    double density = 2650.0;  // kg/m^3
    int material = 0;
    Vec3 velocity = Vec3::Zero();
    std::uint64_t seed = 1;
};

// Appends the block's grains; returns how many. Throws sabo::InputError "<where>: ..." when
// the porosity cannot be reached (a lattice needs spacing >= 2 r_max; random addition jams
// near a porosity of 0.62 for equal spheres).
std::size_t fillPacked(Grains& grains, const PackedBlock& block, const std::string& where);

}  // namespace sabo::solver::dem
