// KernelPairs against brute force (Cabana's neighbour-list tests, docs/architecture.md), and
// the coupling sums over it: the sampling as a walk of the grid, the reaction as a brute-force
// sum over all grains, and both independent of the thread count.
#include <catch2/catch.hpp>
#include <algorithm>
#include <cmath>
#include <iostream>
#include <omp.h>
#include <random>

#include "solver/coupling/GrainFluidForces.hpp"

using namespace sabo::solver;
using namespace sabo::solver::coupling;

namespace {

// 6,000 fluid particles and 700 grains (above the grain loops' parallel threshold) scattered in
// a box, with random velocities, pressures and densities.
struct Mix {
    Particles P;
    dem::Grains G;
    Kernel kernel{KernelType::CubicSpline, 3, 0.0015};
    CellGrid sphGrid, grainGrid;

    Mix() {
        std::mt19937 rng(11);
        std::uniform_real_distribution<double> u(0.0, 1.0);
        const double L = 0.02;
        for (int a = 0; a < 6000; ++a) {
            P.add(Vec3(u(rng), u(rng), u(rng)) * L, Vec3(u(rng) - 0.5, u(rng) - 0.5, u(rng) - 0.5),
                  1e-6 * (0.8 + 0.4 * u(rng)), 1000.0 * (0.98 + 0.04 * u(rng)), 0);
            P.p.back() = 1e4 * u(rng);
        }
        for (int k = 0; k < 700; ++k)
            G.add(Vec3(u(rng), u(rng), u(rng)) * L, Vec3(u(rng) - 0.5, u(rng), 0.0), 0.0002 + 0.0002 * u(rng),
                  2500.0, 0);
        sphGrid.build(P.x, 0.5 * kernel.support());  // the SPH solver's cell: half the SPH support
        grainGrid.build(G.x, kernel.support());
    }
    void buildPairs(KernelPairs& pairs, KernelPairs& grainPairs) const {
        pairs.build(P.x, sphGrid, G.x, kernel, true);
        grainPairs.build(G.x, grainGrid, G.x, kernel, false);
    }
};

// Every listed pair against a walk of the grid (same order) and a brute-force search (same
// set), with exact kernel values; returns the number of pairs.
std::size_t checkAgainstBruteForce(const KernelPairs& pairs, const std::vector<Vec3>& x, const CellGrid& grid,
                                   const std::vector<Vec3>& p, const Kernel& kernel, bool gradients) {
    REQUIRE(pairs.points() == p.size());
    const double r2max = kernel.support() * kernel.support();
    std::size_t total = 0, mismatched = 0;
    for (std::size_t k = 0; k < p.size(); ++k) {
        const KernelPairs::Span near = pairs.of(k);
        std::vector<std::uint32_t> walked, brute;
        grid.forEachNear(x, p[k], kernel.support(), [&](std::uint32_t j, const Vec3&, double) { walked.push_back(j); });
        for (std::uint32_t j = 0; j < x.size(); ++j)
            if ((p[k] - x[j]).squaredNorm() < r2max) brute.push_back(j);
        std::vector<std::uint32_t> listed(near.j, near.j + near.count);
        mismatched += listed != walked;
        std::sort(listed.begin(), listed.end());
        mismatched += listed != brute;
        for (std::uint32_t i = 0; i < near.count; ++i) {
            const double r = (p[k] - x[near.j[i]]).norm();
            mismatched += near.W[i] != kernel.W(r);
            if (gradients) mismatched += near.gradFactor[i] != kernel.gradFactor(r);
        }
        total += near.count;
    }
    CHECK(mismatched == 0);
    CHECK(total == pairs.pairCount());
    CHECK((pairs.of(0).gradFactor != nullptr) == gradients);
    return total;
}

}  // namespace

TEST_CASE("kernel pairs: the particles within 2 h of each point, in the grid's walk order", "[dem][grains]") {
    Mix m;
    KernelPairs pairs, grainPairs;
    m.buildPairs(pairs, grainPairs);
    const std::size_t fluid = checkAgainstBruteForce(pairs, m.P.x, m.sphGrid, m.G.x, m.kernel, true);
    const std::size_t grains = checkAgainstBruteForce(grainPairs, m.G.x, m.grainGrid, m.G.x, m.kernel, false);
    std::cout << "kernel pairs: " << double(fluid) / m.G.size() << " fluid particles and " << double(grains) / m.G.size()
              << " grains per grain\n";
    CHECK(fluid > 20 * m.G.size());
    CHECK(grains > m.G.size());  // each grain lists itself, and some others
}

TEST_CASE("reaction over the pairs equals the brute-force sum over all grains", "[dem][grains]") {
    Mix m;
    KernelPairs pairs, grainPairs;
    m.buildPairs(pairs, grainPairs);
    FluidAtGrains at;
    for (const auto pg : {PressureGradient::ShepardDifference, PressureGradient::LinearFit}) {
        sampleFluidAtGrains(m.P, pairs, m.G, grainPairs, m.kernel, {1e-3}, {.pressure_gradient = pg}, at);
        std::vector<Vec3> force, accel(m.P.size(), Vec3::Zero()), sum;
        grainFluidForces(m.G, at, {}, force);
        addReactionToFluid(m.P, pairs, m.grainGrid, at, force, sum, accel);
        double worst = 0.0, scale = 0.0;
        for (std::size_t a = 0; a < m.P.size(); ++a) {
            Vec3 ref = Vec3::Zero();  // docs/physics.md 4: -sum_k F_k (m_a/rho_a) W_ak / (m_a S_k)
            for (std::size_t k = 0; k < m.G.size(); ++k) {
                const double r = (m.P.x[a] - m.G.x[k]).norm();
                if (r < m.kernel.support() && at.shepard[k] > 0.0)
                    ref -= force[k] * (m.kernel.W(r) / (m.P.rho[a] * at.shepard[k]));
            }
            worst = std::max(worst, (accel[a] - ref).norm());
            scale = std::max(scale, ref.norm());
        }
        std::cout << "reaction vs brute force: max |a - a_ref| = " << worst << " m/s^2 of max |a_ref| " << scale
                  << "\n";
        CHECK(scale > 0.0);
        CHECK(worst <= 1e-12 * scale);
    }
}

TEST_CASE("pairs, sampling and reaction: bit-identical for 1 and 2 threads", "[dem][grains][determinism]") {
    Mix m;
    auto run = [&](int threads, FluidAtGrains& at, std::vector<Vec3>& accel) {
        const int before = omp_get_max_threads();
        omp_set_num_threads(threads);
        KernelPairs pairs, grainPairs;
        m.buildPairs(pairs, grainPairs);
        sampleFluidAtGrains(m.P, pairs, m.G, grainPairs, m.kernel, {1e-3},
                            {.pressure_gradient = PressureGradient::ShepardDifference}, at);
        std::vector<Vec3> force, sum;
        grainFluidForces(m.G, at, {}, force);
        accel.assign(m.P.size(), Vec3::Zero());
        addReactionToFluid(m.P, pairs, m.grainGrid, at, force, sum, accel);
        omp_set_num_threads(before);
    };
    FluidAtGrains one, two;
    std::vector<Vec3> accelOne, accelTwo;
    run(1, one, accelOne);
    run(2, two, accelTwo);
    CHECK(one.shepard == two.shepard);
    CHECK(one.porosity == two.porosity);
    CHECK(one.velocity == two.velocity);
    CHECK(one.gradP == two.gradP);
    CHECK(accelOne == accelTwo);
}
