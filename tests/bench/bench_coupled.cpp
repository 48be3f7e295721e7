// The coupled SPH-DEM-FEM step (CoupledSolver) on a debris-flow-sized mix: a water column
// (~100,000 SPH particles, L0 2 mm) collapsing in a tank onto ~10,000 grains (d 2.7 mm, the
// V6 grains) lying on the floor in front of it. Prints particle-steps per second (SPH +
// grains per SPH step) and the share of the wall time in SPH, DEM and coupling.
//   bench_coupled [sph=100000] [grains=10000] [steps=30]
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <omp.h>

#include "solver/CoupledSolver.hpp"
#include "solver/core/HydrostaticStart.hpp"
#include "solver/core/ParticleFill.hpp"
#include "solver/dem/GrainFill.hpp"

using namespace sabo::solver;
using Clock = std::chrono::steady_clock;

int main(int argc, char** argv) {
    const int nSph = argc > 1 ? std::atoi(argv[1]) : 100000;
    const int nGrains = argc > 2 ? std::atoi(argv[2]) : 10000;
    const int steps = argc > 3 ? std::atoi(argv[3]) : 30;
    const double L0 = 0.002, r = 0.00135, g = 9.81;
    // Column a x W x 2a of fluid, a = W: nSph = 2 (a/L0)^3.
    const int n = int(std::round(std::cbrt(nSph / 2.0)));
    const double a = n * L0, W = a, H = 2 * a, length = 4 * a;
    SolverConfig c;
    c.dim = 3;
    c.particle_spacing = L0;
    c.h_over_L0 = 1.25;
    MaterialParams water;
    water.c0 = 10.0 * std::sqrt(2 * g * H);
    Solver sph(c, {water});
    fillBox(sph.particles(), {0, 0, 0}, {a, W, H}, L0, 3, 0, water);
    setHydrostatic(sph.particles(), 0, sph.particles().size(), water, g, Vec3::UnitZ(), H);
    dem::DemParams dp;
    dp.normk = -1.0e3;  // paper's lab-test stiffness
    dp.wall.stiffness = 1.0e3;
    dem::DemStepper dem(dp, {dem::GrainMaterial{.density = 2500.0, .youngs_modulus = 1e8, .poisson = 0.2}});
    const double spacing = 2.0 * r * 1.05;
    const double bedLength = length - a - 2 * spacing;
    const int perLayer = int(bedLength / spacing) * int(W / spacing);
    const int layers = std::max(1, (nGrains + perLayer - 1) / std::max(1, perLayer));
    dem::fillLattice(dem.grains(), {.lo = Vec3(a + spacing, 0, 0), .hi = Vec3(length - spacing, W, layers * spacing),
                                    .spacing = spacing, .radiusMin = r, .radiusMax = r, .density = 2500.0,
                                    .jitter = 0.00003});
    CoupledSolver run(std::move(sph), std::move(dem), CouplingParams{});
    run.addWalls(openBox({0, 0, 0}, {length, W, 1.5 * H}, 3), "tank");
    run.initialize();
    const std::size_t nP = run.sph().particles().size(), nG = run.dem().grains().size();
    const auto t0 = Clock::now();
    const std::int64_t sub0 = run.dem().substepCount();
    const PhaseTimes p0 = run.phaseTimes();
    for (int s = 0; s < steps; ++s) run.step();
    const double wall = std::chrono::duration<double>(Clock::now() - t0).count();
    const PhaseTimes& p = run.phaseTimes();
    const double sphT = p.sph - p0.sph, demT = p.dem - p0.dem, cplT = p.coupling - p0.coupling;
    const double total = sphT + demT + cplT;
    std::printf("bench_coupled: %zu SPH + %zu grains, %d threads, %d SPH steps (dt %.2e s, %.1f DEM sub-steps each)\n",
                nP, nG, omp_get_max_threads(), steps, run.time() / steps,
                double(run.dem().substepCount() - sub0) / steps);
    std::printf("  %.3f s per coupled step; %.3g particle-steps/s (SPH + grains), %.3g SPH particle-steps/s\n",
                wall / steps, double(nP + nG) * steps / wall, double(nP) * steps / wall);
    std::printf("  time shares: SPH %.1f%%, DEM %.1f%%, coupling (sampling, drag, buoyancy, reaction) %.1f%%\n",
                100 * sphT / total, 100 * demT / total, 100 * cplT / total);
    return 0;
}
