// Neighbour search against brute force (Cabana's neighbor_unit_test pattern).
#include <algorithm>
#include <catch2/catch.hpp>
#include <random>
#include <vector>

#include "solver/neighbors/CellGrid.hpp"

using namespace sabo::solver;

namespace {
std::vector<Vec3> randomCloud(std::size_t n, int dim, unsigned seed) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    std::vector<Vec3> x(n);
    for (auto& p : x) p = Vec3(u(rng), dim == 2 ? 0.0 : u(rng) * 0.5, u(rng) * 2.0);
    // A dense clump and exact duplicates stress the cell bookkeeping.
    for (std::size_t i = 0; i < n / 10; ++i) x[i] = Vec3(0.3 + 0.01 * u(rng), dim == 2 ? 0.0 : 0.01 * u(rng), 0.0);
    x[n - 1] = x[n - 2];
    return x;
}
}  // namespace

TEST_CASE("cell grid finds exactly the brute-force neighbours", "[neighbors]") {
    // Cells as large as the radius (27-cell search) and half of it (125 cells, the solver's).
    for (const double cellOverRadius : {1.0, 0.5})
    for (int dim : {2, 3}) {
        const auto x = randomCloud(2000, dim, 7u + dim);
        const double radius = 0.15;
        CellGrid grid;
        grid.build(x, cellOverRadius * radius);
        // order() is a permutation.
        std::vector<std::uint32_t> sorted = grid.order();
        std::sort(sorted.begin(), sorted.end());
        for (std::size_t k = 0; k < sorted.size(); ++k) REQUIRE(sorted[k] == k);

        std::size_t mismatches = 0, pairs = 0;
        for (std::size_t i = 0; i < x.size(); ++i) {
            std::vector<std::uint32_t> found, brute;
            grid.forEachNeighbor(x, i, radius, [&](std::uint32_t j, const Vec3& xij, double r2) {
                found.push_back(j);
                CHECK(r2 == (x[i] - x[j]).squaredNorm());
                CHECK(xij == x[i] - x[j]);
            });
            for (std::uint32_t j = 0; j < x.size(); ++j)
                if ((x[i] - x[j]).squaredNorm() < radius * radius) brute.push_back(j);
            std::sort(found.begin(), found.end());
            pairs += brute.size();
            if (found != brute) ++mismatches;
        }
        INFO("dim " << dim << ", cell/radius " << cellOverRadius << ": " << pairs << " brute-force pairs");
        CHECK(mismatches == 0);
        CHECK(pairs > 4 * x.size());  // the test exercised real neighbourhoods
    }
}

TEST_CASE("cell grid order is reproducible across rebuilds", "[neighbors]") {
    auto x = randomCloud(500, 3, 3u);
    CellGrid a, b;
    a.build(x, 0.2);
    b.build(x, 0.2);
    CHECK(a.order() == b.order());
}

TEST_CASE("cell grid reports a diverged particle", "[neighbors]") {
    std::vector<Vec3> x{{0, 0, 0}, {std::nan(""), 0, 0}};
    CellGrid g;
    CHECK_THROWS_AS(g.build(x, 0.1), std::runtime_error);
    std::vector<Vec3> far{{0, 0, 0}, {1e9, 1e9, 1e9}};
    CHECK_THROWS_AS(g.build(far, 0.1), std::runtime_error);
}

TEST_CASE("cell grid queries around arbitrary points match brute force", "[neighbors]") {
    // Points inside, on cell faces and outside the particles' bounding box, radii that are
    // not multiples of the cell (the row-range pruning must stay conservative), and a
    // radius several cells wide (the coupling queries the fluid grid that way).
    const auto x = randomCloud(3000, 3, 11u);
    CellGrid grid;
    const double cell = 0.1;
    grid.build(x, cell);
    std::mt19937 rng(5u);
    std::uniform_real_distribution<double> u(-1.4, 1.4);
    std::vector<Vec3> points;
    for (int k = 0; k < 300; ++k) points.emplace_back(u(rng), u(rng), 1.5 * u(rng));
    for (const Vec3& p : x) if (points.size() < 600) points.push_back(p);  // on particles
    points.emplace_back(-1.0 + cell, 0.0, 0.0);  // near cell faces of the grid's origin
    points.emplace_back(0.3, 0.0, 0.0);          // inside the dense clump
    std::size_t mismatches = 0, pairs = 0;
    for (const double radius : {0.05, 0.1, 0.137, 0.2, 0.35}) {
        for (const Vec3& p : points) {
            std::vector<std::uint32_t> found, brute;
            grid.forEachNear(x, p, radius, [&](std::uint32_t j, const Vec3& d, double r2) {
                found.push_back(j);
                CHECK(r2 == d.squaredNorm());
            });
            for (std::uint32_t j = 0; j < x.size(); ++j)
                if ((p - x[j]).squaredNorm() < radius * radius) brute.push_back(j);
            std::sort(found.begin(), found.end());
            pairs += brute.size();
            if (found != brute) ++mismatches;
        }
    }
    INFO(pairs << " brute-force pairs");
    CHECK(mismatches == 0);
    CHECK(pairs > 10 * points.size());
}
