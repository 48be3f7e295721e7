// SPH-DEM coupling units on a debris-flow-sized mix: ~100,000 SPH particles (a still,
// hydrostatic lattice standing in for the slurry) and ~10,000 grains settled on a floor.
// Times one coupled step of each unit -- neighbour grids, fluid sampling at the grains
// (porosity, velocity, pressure gradient), drag + buoyancy, reaction on the fluid -- and a
// DEM advance with the sub-steps that one SPH step of dt_sph = 1e-4 s needs.
//   bench_dem_coupling [sph=100000] [grains=10000] [steps=20] [hc=1.25] [gradient=linear_fit]
// gradient: linear_fit, shepard_difference or gated_fit (coupling.pressure_gradient).
// hc: the coupling smoothing length h_c in units of L0. 1.25 (= the SPH h here) gives ~60
// fluid particles per grain; 2.06 is the Yohutagawa main resolution's ratio (h_c = 1.5 d =
// 1.65 m at L0 0.8 m), ~300 per grain.
// The SPH terms themselves belong to the Solver (bench there); this isolates DEM + coupling.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <omp.h>

#include "solver/coupling/GrainFluidForces.hpp"
#include "solver/dem/DemStepper.hpp"
#include "solver/dem/GrainFill.hpp"

using namespace sabo::solver;
using Clock = std::chrono::steady_clock;

static double since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

int main(int argc, char** argv) {
    const int nSph = argc > 1 ? std::atoi(argv[1]) : 100000;
    const int nGrains = argc > 2 ? std::atoi(argv[2]) : 10000;
    const int steps = argc > 3 ? std::atoi(argv[3]) : 20;
    const double hcOverL0 = argc > 4 ? std::atof(argv[4]) : 1.25;
    const char* gradient = argc > 5 ? argv[5] : "linear_fit";
    coupling::SamplingParams sampling;
    if (const auto g = coupling::pressureGradientNamed(gradient)) sampling.pressure_gradient = *g;
    else {
        std::fprintf(stderr, "bench_dem_coupling: gradient '%s': expected linear_fit, shepard_difference or gated_fit\n",
                     gradient);
        return 2;
    }
    // Box L x L x H of fluid, L0 = 2 mm; grains d = 2.7 mm (V6) in its lower part.
    const double L0 = 0.002, h = 1.25 * L0, rho = 1000.0, r = 0.00135;
    const int side = int(std::cbrt(nSph / 2.0));  // lattice side x side x 2 side
    const double L = side * L0, H = 2 * side * L0;
    Particles P;
    for (int k = 0; k < 2 * side; ++k)
        for (int j = 0; j < side; ++j)
            for (int i = 0; i < side; ++i) {
                P.add(L0 * Vec3(i + 0.5, j + 0.5, k + 0.5), Vec3::Zero(), rho * L0 * L0 * L0, rho, 0);
                P.p.back() = rho * 9.81 * (H - P.x.back().z());
            }
    dem::DemParams dp;
    dp.normk = -1.0e3;  // paper's lab-test stiffness
    dp.wall.stiffness = 1.0e3;
    dem::DemStepper stepper(dp, {dem::GrainMaterial{.density = 2500.0, .youngs_modulus = 1e8, .poisson = 0.2}});
    const double spacing = 2.0 * r * 1.05;
    const int perLayer = int(L / spacing) * int(L / spacing);
    const int layers = std::max(1, nGrains / std::max(1, perLayer));
    dem::fillLattice(stepper.grains(), {.lo = Vec3(0, 0, 0.0005), .hi = Vec3(L, L, 0.0005 + layers * spacing),
                                        .spacing = spacing, .radiusMin = r, .radiusMax = r, .density = 2500.0,
                                        .jitter = 0.00003});
    stepper.addWalls(openBox(Vec3(0, 0, 0), Vec3(L, L, H), 3));
    stepper.initialize();
    dem::Grains& G = stepper.grains();
    const Kernel kernel(KernelType::CubicSpline, 3, hcOverL0 * L0);
    CellGrid sphGrid, grainGrid;
    coupling::KernelPairs pairs, grainPairs;
    coupling::FluidAtGrains at;
    std::vector<Vec3> force, accel(P.size(), Vec3::Zero()), sum;
    double tGrid = 0, tPairs = 0, tSample = 0, tForce = 0, tReact = 0, tDem = 0;
    int sub = 0;
    const double dtSph = 1e-4;
    for (int s = 0; s < steps; ++s) {
        auto t = Clock::now();
        sphGrid.build(P.x, h);  // the SPH solver's cell: half its support
        grainGrid.build(G.x, kernel.support());
        tGrid += since(t);
        t = Clock::now();
        pairs.build(P.x, sphGrid, G.x, kernel, true);
        grainPairs.build(G.x, grainGrid, G.x, kernel, false);
        tPairs += since(t);
        t = Clock::now();
        coupling::sampleFluidAtGrains(P, pairs, G, grainPairs, kernel, {1e-3}, sampling, at);
        tSample += since(t);
        t = Clock::now();
        coupling::grainFluidForces(G, at, {}, force);
        G.fExt = force;
        tForce += since(t);
        t = Clock::now();
        coupling::addReactionToFluid(P, pairs, grainGrid, at, force, sum, accel);
        tReact += since(t);
        t = Clock::now();
        sub += stepper.advance(dtSph);
        tDem += since(t);
    }
    const double total = tGrid + tPairs + tSample + tForce + tReact + tDem;
    const double coupling = tGrid + tPairs + tSample + tForce + tReact;
    std::printf("bench_dem_coupling: %zu SPH, %zu grains, h_c = %.2f L0 (%.0f fluid particles per grain), %d threads, "
                "%d steps of %.0e s (%d DEM sub-steps each)\n",
                P.size(), G.size(), hcOverL0, double(pairs.pairCount()) / double(G.size()), omp_get_max_threads(), steps,
                dtSph, sub / steps);
    std::printf("  per step: coupling %.2f ms (grids %.2f, pairs %.2f, sampling %.2f, drag+buoyancy %.2f, reaction %.2f), "
                "DEM %.2f ms; shares coupling %.0f %%, DEM %.0f %%\n",
                1e3 * coupling / steps, 1e3 * tGrid / steps, 1e3 * tPairs / steps, 1e3 * tSample / steps, 1e3 * tForce / steps,
                1e3 * tReact / steps, 1e3 * tDem / steps, 100 * coupling / total, 100 * tDem / total);
    std::printf("  coupling throughput %.3g (SPH + grain)-particle-steps/s; DEM %.3g grain-substeps/s\n",
                double(P.size() + G.size()) * steps / coupling, double(G.size()) * sub / tDem);
}
