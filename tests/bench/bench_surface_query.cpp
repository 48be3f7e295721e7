// Wall-query throughput: closest triangle per part within a radius, as the SPH solver asks
// for every particle every step (mirror walls reach 2h). A hilly terrain of edge-`edge`
// triangles (like build-terrain's 2 m flow-path mesh) with points in a layer `depth` deep
// above it, queried in cell order as the solver's sorted particles are.
//   bench_surface_query [radius=2.08] [edge=2] [depth=4] [skin=0]
// skin > 0: the solver's path, each point asks a candidate list made (candidatesNear) at a
// point up to `skin` away, as a particle that has moved since; the hits are the same, so
// the checksum must equal the skin = 0 (bins) one.
// Prints queries per second and hits per query (1 thread).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <random>

#include "../solver/DemTestSupport.hpp"
#include "solver/walls/RigidSurface.hpp"

using namespace sabo::solver;

int main(int argc, char** argv) {
    const double radius = argc > 1 ? std::atof(argv[1]) : 2.08;
    const double edge = argc > 2 ? std::atof(argv[2]) : 2.0;
    const double depth = argc > 3 ? std::atof(argv[3]) : 4.0;
    const double skin = argc > 4 ? std::atof(argv[4]) : 0.0;
    const double L = 400.0;
    auto z = [](double x, double y) { return 0.2 * y + 8.0 * std::sin(x / 40.0) * std::cos(y / 55.0); };
    TriangleSurface s = sabo::test::planeSurface(Vec3(0.5 * L, 0.5 * L, 0), Vec3::UnitX(), Vec3::UnitY(), 0.5 * L,
                                           int(L / edge), "terrain");
    for (Vec3& p : s.nodes) p.z() = z(p.x(), p.y());
    const RigidSurface surf(s, radius + skin);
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
    // Lists made where each point was up to `skin` ago (reused for all 5 repetitions, as
    // a particle reuses its list for many steps), 32 slots each as the solver's (an
    // overflowing point asks the bins).
    constexpr std::uint32_t capacity = 32;
    std::vector<std::uint32_t> lists(skin > 0 ? points.size() * capacity : 0), counts(points.size());
    long listed = 0;
    if (skin > 0) {
        std::uniform_real_distribution<double> off(-1.0, 1.0);
        for (std::size_t i = 0; i < points.size(); ++i) {
            Vec3 d(off(rng), off(rng), off(rng));
            const Vec3 earlier = points[i] + (0.999 * skin * off(rng) * off(rng) / std::max(d.norm(), 1e-9)) * d;
            counts[i] = surf.candidatesNear(earlier, radius, skin, lists.data() + i * capacity, capacity);
            listed += counts[i];
        }
    }
    long hits = 0;
    double checksum = 0;
    const auto t0 = std::chrono::steady_clock::now();
    for (int rep = 0; rep < 5; ++rep)
        for (std::size_t i = 0; i < points.size(); ++i) {
            auto take = [&](const SurfaceHit& hit) { ++hits, checksum += hit.distance; };
            if (skin > 0 && counts[i] <= capacity)
                surf.forEachPartHitAmong(points[i], radius, lists.data() + i * capacity,
                                         lists.data() + i * capacity + counts[i], take);
            else
                surf.forEachPartHit(points[i], radius, take);
        }
    const double sec = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const double queries = 5.0 * double(points.size());
    std::printf("%zu triangles, radius %.3g m, skin %.3g m (%.1f candidates per list): %.3g queries/s, "
                "%.3f hits per query (checksum %.6f)\n",
                s.triangles.size(), radius, skin, double(listed) / double(points.size()), queries / sec,
                hits / queries, checksum);
}
