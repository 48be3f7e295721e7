// Wall-query throughput: closest triangle per part within a radius, as the SPH solver asks
// for every particle every step (mirror walls reach 2h). A hilly terrain of edge-`edge`
// triangles (like build-terrain's 2 m flow-path mesh) with points in a layer `depth` deep
// above it, queried in cell order as the solver's sorted particles are.
//   bench_surface_query [radius=2.08] [edge=2] [depth=4]
// Prints queries per second and hits per query (1 thread).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <random>

#include "../solver/DemTestSupport.hpp"
#include "solver/fem/RigidSurface.hpp"

using namespace sabo::solver;

int main(int argc, char** argv) {
    const double radius = argc > 1 ? std::atof(argv[1]) : 2.08;
    const double edge = argc > 2 ? std::atof(argv[2]) : 2.0;
    const double depth = argc > 3 ? std::atof(argv[3]) : 4.0;
    const double L = 400.0;
    auto z = [](double x, double y) { return 0.2 * y + 8.0 * std::sin(x / 40.0) * std::cos(y / 55.0); };
    TriangleSurface s = sabo::test::planeSurface(Vec3(0.5 * L, 0.5 * L, 0), Vec3::UnitX(), Vec3::UnitY(), 0.5 * L,
                                           int(L / edge), "terrain");
    for (Vec3& p : s.nodes) p.z() = z(p.x(), p.y());
    const RigidSurface surf(s, radius);
    std::mt19937 rng(1);
    std::uniform_real_distribution<double> u(0.1 * L, 0.9 * L), h(0.0, depth);
    std::vector<Vec3> points(200000);
    for (auto& p : points) {
        const double x = u(rng), y = u(rng);
        p = Vec3(x, y, z(x, y) + h(rng));
    }
    // In cell order, as the solver's particles are (sorted every few steps).
    std::sort(points.begin(), points.end(), [&](const Vec3& a, const Vec3& b) {
        const int ja = int(a.y() / radius), jb = int(b.y() / radius);
        return ja != jb ? ja < jb : a.x() < b.x();
    });
    long hits = 0;
    double checksum = 0;
    const auto t0 = std::chrono::steady_clock::now();
    for (int rep = 0; rep < 5; ++rep)
        for (const auto& p : points)
            surf.forEachPartHit(p, radius, [&](const SurfaceHit& hit) { ++hits, checksum += hit.distance; });
    const double sec = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const double queries = 5.0 * double(points.size());
    std::printf("%zu triangles, radius %.3g m: %.3g queries/s, %.3f hits per query (checksum %.6f)\n",
                s.triangles.size(), radius, queries / sec, hits / queries, checksum);
}
