// SPHERIC-style 3D dam break with an obstacle (Kleefsman et al. 2005; the stock
// "CaseDambreak" of DualSPHysics): tank 1.6 x 0.67 x 0.4 m, water column 0.4 x 0.67 x 0.3 m
// against x = 0, a 0.12 x 0.12 x 0.45 m block at x = 0.9 m (centred in y).
//
//   bench_sph_dambreak_obstacle [dp_m] [setting] [t_end_s | steps:N] [threads...]
//     setting: defaults  (our SolverConfig defaults: cubic, h = 1.25 dp, CFL 0.25)
//              reference (DualSPHysics' stock setting: cubic, h = 1.732 dp, CFL 0.2,
//                         c0 = 33.5 m/s, alpha = 0.1)
//   e.g. bench_sph_dambreak_obstacle 0.013 reference 0.3 2      (time to solution)
//        bench_sph_dambreak_obstacle 0.0117 defaults steps:200 1 2   (~50,000 particles)
//        bench_sph_dambreak_obstacle 0.00738 defaults steps:50 1 2   (~200,000 particles)
// Prints particle-steps/s and pair interactions/s (both passes of a step count one pair
// each; the mirror images behind walls count as pairs) per thread count, and the parallel
// efficiency against the first thread count given.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <omp.h>
#include <string>
#include <vector>

#include "solver/Solver.hpp"
#include "solver/core/HydrostaticStart.hpp"
#include "solver/core/ParticleFill.hpp"

using namespace sabo::solver;

namespace {
struct Result {
    double seconds, simTime;
    std::int64_t steps, particleSteps, pairs;
};

Result run(double dp, bool reference, double tEnd, std::int64_t maxSteps, int threads) {
    omp_set_num_threads(threads);
    SolverConfig c;
    c.dim = 3;
    c.particle_spacing = dp;
    MaterialParams water;
    water.c0 = 33.5;  // 10 x sqrt(g H) scale of the case; the reference code's value
    if (reference) {
        c.h_over_L0 = 1.732;
        c.cfl = 0.2;
        c.av_alpha = 0.1;
    }
    Solver s(c, {water});
    // Column sized to whole particle counts, so no particle starts inside a wall's radius.
    auto fit = [&](double extent) { return std::floor(extent / dp + 1e-9) * dp; };
    fillBox(s.particles(), {0, 0, 0}, {fit(0.4), fit(0.67), fit(0.3)}, dp, 3, 0, water);
    setHydrostatic(s.particles(), 0, s.particles().size(), water, 9.81, Vec3::UnitZ(), fit(0.3));
    s.addWalls(openBox({0, 0, 0}, {1.6, 0.67, 0.4}, 3, "tank "), "tank");
    s.addWalls(solidBox({0.9, 0.275, 0.0}, {1.02, 0.395, 0.45}, "obstacle"), "obstacle");
    s.initialize();
    const auto t0 = std::chrono::steady_clock::now();
    Result r{0, 0, 0, 0, 0};
    while (s.time() < tEnd && r.steps < maxSteps) {
        s.step();
        ++r.steps;
        r.particleSteps += std::int64_t(s.particles().size());
        r.pairs += 2 * s.lastPairCount();  // kinematics pass + momentum pass
    }
    r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    r.simTime = s.time();
    std::printf("  %zu particles, %s, %d thread(s): %lld steps to t = %.4f s in %.2f s: %.3g particle-steps/s, "
                "%.3g pair interactions/s, %.0f pairs per particle\n",
                s.particles().size(), reference ? "cubic h = 1.732 dp CFL 0.2" : "defaults", threads,
                (long long)r.steps, r.simTime, r.seconds, r.particleSteps / r.seconds, r.pairs / r.seconds,
                0.5 * double(r.pairs) / double(r.particleSteps));
    std::fflush(stdout);
    return r;
}
}  // namespace

int main(int argc, char** argv) {
    const double dp = argc > 1 ? std::atof(argv[1]) : 0.013;
    const bool reference = argc > 2 ? std::string(argv[2]) == "reference" : true;
    const std::string end = argc > 3 ? argv[3] : "steps:100";
    double tEnd = 1e30;
    std::int64_t maxSteps = INT64_MAX;
    if (end.rfind("steps:", 0) == 0)
        maxSteps = std::atoll(end.c_str() + 6);
    else
        tEnd = std::atof(end.c_str());
    std::vector<int> threads;
    for (int k = 4; k < argc; ++k) threads.push_back(std::atoi(argv[k]));
    if (threads.empty()) threads = {1, 2};
    std::printf("SPH dam break with obstacle, dp = %g m\n", dp);
    std::vector<Result> results;
    for (int t : threads) results.push_back(run(dp, reference, tEnd, maxSteps, t));
    for (std::size_t k = 1; k < results.size(); ++k) {
        const double speedup = (results[k].pairs / results[k].seconds) / (results[0].pairs / results[0].seconds);
        std::printf("  parallel efficiency %d vs %d threads: %.0f%%\n", threads[k], threads[0],
                    100.0 * speedup * threads[0] / threads[k]);
    }
}
