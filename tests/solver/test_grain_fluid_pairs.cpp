// GrainFluidPairs against brute force (Cabana's neighbour-list tests, ARCHITECTURE.md), and
// the coupling sums over it: the sampling as a walk of the grid, the reaction as a brute-force
// sum over all grains, and both independent of the thread count.
#include <catch2/catch.hpp>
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
};

}  // namespace

TEST_CASE("grain-fluid pairs: the fluid particles within 2 h_c of each grain, in the grid's walk order",
          "[dem][grains]") {
    Mix m;
    GrainFluidPairs pairs;
    pairs.build(m.P.x, m.sphGrid, m.G.x, m.kernel);
    REQUIRE(pairs.grains() == m.G.size());
    const double r2max = m.kernel.support() * m.kernel.support();
    std::size_t total = 0, mismatched = 0;
    for (std::size_t k = 0; k < m.G.size(); ++k) {
        const GrainFluidPairs::Span near = pairs.of(k);
        std::vector<std::uint32_t> walked, brute;
        m.sphGrid.forEachNear(m.P.x, m.G.x[k], m.kernel.support(),
                              [&](std::uint32_t a, const Vec3&, double) { walked.push_back(a); });
        for (std::uint32_t a = 0; a < m.P.size(); ++a)
            if ((m.G.x[k] - m.P.x[a]).squaredNorm() < r2max) brute.push_back(a);
        std::vector<std::uint32_t> listed(near.a, near.a + near.count);
        mismatched += listed != walked;
        std::sort(listed.begin(), listed.end());
        mismatched += listed != brute;
        for (std::uint32_t i = 0; i < near.count; ++i) {
            const double r = (m.G.x[k] - m.P.x[near.a[i]]).norm();
            mismatched += near.W[i] != m.kernel.W(r) || near.gradFactor[i] != m.kernel.gradFactor(r);
        }
        total += near.count;
    }
    std::cout << "grain-fluid pairs: " << total << " pairs, " << double(total) / m.G.size() << " per grain\n";
    CHECK(total == pairs.pairCount());
    CHECK(total > 20 * m.G.size());
    CHECK(mismatched == 0);
}

TEST_CASE("reaction over the pairs equals the brute-force sum over all grains", "[dem][grains]") {
    Mix m;
    GrainFluidPairs pairs;
    pairs.build(m.P.x, m.sphGrid, m.G.x, m.kernel);
    FluidAtGrains at;
    for (const auto pg : {PressureGradient::ShepardDifference, PressureGradient::LinearFit}) {
        sampleFluidAtGrains(m.P, pairs, m.G, m.grainGrid, m.kernel, {1e-3}, {.pressure_gradient = pg}, at);
        std::vector<Vec3> force, accel(m.P.size(), Vec3::Zero()), sum;
        grainFluidForces(m.G, at, {}, force);
        addReactionToFluid(m.P, pairs, m.grainGrid, at, force, sum, accel);
        double worst = 0.0, scale = 0.0;
        for (std::size_t a = 0; a < m.P.size(); ++a) {
            Vec3 ref = Vec3::Zero();  // PHYSICS.md 4: -sum_k F_k (m_a/rho_a) W_ak / (m_a S_k)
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
        GrainFluidPairs pairs;
        pairs.build(m.P.x, m.sphGrid, m.G.x, m.kernel);
        sampleFluidAtGrains(m.P, pairs, m.G, m.grainGrid, m.kernel, {1e-3},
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
