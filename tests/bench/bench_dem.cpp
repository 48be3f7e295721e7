// DEM throughput: a block of grains collapsing in an open box (grain-grain and grain-wall
// contacts, tangential history, rolling resistance), as in a debris front.
//   bench_dem [grains=10000] [substeps=2000]
// Prints grain-steps per second, contacts per grain and the time share of the force pass.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <omp.h>

#include "solver/dem/DemStepper.hpp"
#include "solver/dem/GrainFill.hpp"

using namespace sabo::solver;
using namespace sabo::solver::dem;

int main(int argc, char** argv) {
    const int target = argc > 1 ? std::atoi(argv[1]) : 10000;
    const int steps = argc > 2 ? std::atoi(argv[2]) : 2000;
    const double r = 0.005, spacing = 0.0105;
    const int side = std::max(2, int(std::cbrt(target / 2.0)));  // block 2 side x side x side
    DemParams p;
    p.normk = -2.0e4;
    p.wall.stiffness = 2.0e4;
    DemStepper dem(p, {GrainMaterial{}});
    fillLattice(dem.grains(), {.lo = Vec3(0, 0, 0.001), .hi = Vec3(side * spacing, side * spacing, 2 * side * spacing),
                               .spacing = spacing, .radiusMin = 0.9 * r, .radiusMax = r, .density = 2650.0,
                               .jitter = 0.0001, .seed = 3});
    const double L = 2.0 * side * spacing;
    dem.addWalls(openBox(Vec3(0, 0, 0), Vec3(L, side * spacing, L), 3));
    dem.initialize();
    const auto n = dem.grains().size();
    const double h = dem.criticalStep();
    dem.advance(0.1);  // let the block settle onto the floor and start to collapse, so contacts exist
    const auto t0 = std::chrono::steady_clock::now();
    dem.advance(steps * h, steps);
    const double sec = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    long contacts = 0;
    for (auto c : dem.grains().contacts) contacts += c;
    std::printf("bench_dem: %zu grains, %d sub-steps of %.3g s, %d threads: %.3f s, %.3g grain-steps/s, "
                "%.2f contacts/grain, %lld neighbour rebuilds\n",
                n, steps, h, omp_get_max_threads(), sec, double(n) * steps / sec, double(contacts) / n,
                (long long)dem.rebuildCount());
}
