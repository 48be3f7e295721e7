// V5 (docs/validation.md): the solid-liquid two-phase dam break of
// data/validation/dambreak_two_phase run through `pipeline simulate` at a coarse
// resolution (L0 5 mm instead of 2 mm, h/L0 1.3, c0 15 m/s instead of 1480: >= 10 x the
// 1.4 m/s velocity scale; one thread), 0-0.2 s. Reports the water and grain fronts and the grain volume
// concentration downstream of the gate every 0.01 s, and the water front against Martin &
// Moyce's (1952) dry-bed surge of the same column (a = 0.05 m, height 2a; docs/validation.md V2):
// the only digitised reference we hold -- docs/validation.md gives no V5 curves.
// Known: at this coarse L0 the surge outruns both the data and Ritter's bound; at the study's
// L0 2 mm it runs 8-10 % ahead of Martin & Moyce with either coupling model, under Ritter's bound
// (docs/validation.md V5): the excess is the resolution's.
// With SABO_VALIDATION_OUT=DIR the table goes to DIR/v5_two_phase.csv
// (scripts/v5-two-phase-figure plots it). Report runs: SABO_V5_L0 (m, default 0.005) and
// SABO_V5_SET="key=value;..." (more --set options, e.g. coupling.model); the run's deadline
// grows with (0.005 / L0)^4.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fmt/format.h>
#include <fstream>
#include <iostream>

#include "FrontCurve.hpp"
#include "PipelineRun.hpp"
#include "TestSupport.hpp"
#include "solver/dem/Grains.hpp"
#include "solver/io/GrainSnapshot.hpp"
#include "solver/io/Snapshot.hpp"

using namespace sabo;
using namespace sabo::test::run;
namespace fs = std::filesystem;

namespace {

test::Curve martinMoyce() { return test::readCurve("data/validation/dambreak_martin_moyce/front_a2.25in.csv"); }

}  // namespace

TEST_CASE("V5: two-phase dam break -- water and grain fronts, grain concentration (coarse)", "[validation][V5]") {
    test::ScratchDir dir("v5");
    const fs::path file = test::sourceDir() / "data/validation/dambreak_two_phase/case.toml";
    const double L0 = std::stod(env("SABO_V5_L0", "0.005")), a = 0.05, gate = 0.05;
    std::vector<std::string> args = {
        "simulate", "--case", file.string(), "--out", (dir / "out").string(), "--threads", "1",
        "--set", fmt::format("simulate.particle_spacing={}", L0), "--set", "simulate.h_over_L0=1.3",
        "--set", "material[0].c0=15", "--set", "simulate.output_interval=0.01", "--set", "simulate.probe_interval=0.01"};
    const std::string extra = env("SABO_V5_SET", "");
    for (std::size_t b = 0; b < extra.size();) {
        const std::size_t e = std::min(extra.find(';', b), extra.size());
        if (e > b) args.insert(args.end(), {"--set", extra.substr(b, e - b)});
        b = e + 1;
    }
    const int deadline = int(600.0 * std::pow(0.005 / L0, 4));
    const Run r = finish(start(args, dir / "v5.log"), dir / "v5.log", deadline);
    INFO(r.log);
    REQUIRE(r.exitCode == 0);
    const fs::path out = dir / "out/simulate/snapshots";
    const double timeScale = std::sqrt(2.0 * 9.81 / a);
    const test::Curve mm = martinMoyce();

    std::ostringstream table;
    table << "time_s,water_front_m,grain_front_m,grain_concentration,martin_moyce_front_m\n";
    double rms = 0, grainMass0 = -1;
    int compared = 0;
    bool grainsBehind = true, grainsInside = true, massKept = true;
    double grainFrontEnd = 0, lastTime = 0, lastWater = 0, fastest = 0;
    for (int k = 0;; ++k) {
        const fs::path pf = out / fmt::format("particles_{:06d}.h5", k), gf = out / fmt::format("grains_{:06d}.h5", k);
        if (!fs::exists(pf)) break;
        const auto s = solver::io::readSnapshot(pf);
        const auto g = solver::io::readGrainSnapshot(gf);
        REQUIRE(g.time == s.time);
        double water = 0, grain = 0, fluidVolume = 0, solidVolume = 0, mass = 0;
        for (std::size_t i = 0; i < s.particles.size(); ++i) {
            water = std::max(water, s.particles.x[i].x() + 0.5 * L0);
            // The liquid's own volume: m / rho is the mixture's with the locally averaged coupling.
            if (s.particles.x[i].x() > gate) fluidVolume += s.particles.eps[i] * s.particles.m[i] / s.particles.rho[i];
        }
        for (std::size_t i = 0; i < g.grains.size(); ++i) {
            const auto& x = g.grains.x[i];
            const double rad = g.grains.radius[i];
            grain = std::max(grain, x.x() + rad);
            if (x.x() > gate) solidVolume += solver::dem::sphereVolume(rad);
            mass += g.grains.m[i];
            grainsInside &= x.x() > 0 && x.x() < 0.4 && x.y() > 0 && x.y() < 0.1 && x.z() > 0;
        }
        if (grainMass0 < 0) grainMass0 = mass;
        massKept &= std::abs(mass - grainMass0) < 1e-12 * grainMass0;
        grainsBehind &= grain <= water + 2 * L0;
        grainFrontEnd = grain;
        if (s.time > 0 && water < 0.4 - L0) fastest = std::max(fastest, (water - lastWater) / (s.time - lastTime));
        lastTime = s.time, lastWater = water;
        const double C = solidVolume + fluidVolume > 0 ? solidVolume / (solidVolume + fluidVolume) : 0.0;
        const double T = s.time * timeScale;
        const bool inRange = T >= mm.T.front() && T <= mm.T.back();
        const double ref = inRange ? a * test::interpolate(mm.T, mm.Z, T) : NAN;
        if (inRange) {
            rms += std::pow((water - ref) / ref, 2);
            ++compared;
        }
        table << fmt::format("{:.4f},{:.5f},{:.5f},{:.4f},{}\n", s.time, water, grain, C,
                             inRange ? fmt::format("{:.5f}", ref) : std::string(""));
    }
    rms = std::sqrt(rms / std::max(compared, 1));
    std::cout << fmt::format("V5 two-phase dam break (L0 {} mm, c0 15 m/s, 0-0.2 s{}):\n", 1e3 * L0,
                             extra.empty() ? "" : ", " + extra)
              << table.str()
              << fmt::format("V5: water front vs Martin & Moyce dry-bed surge (same column): RMS relative difference "
                             "{:.1f}% over {} times\n",
                             100 * rms, compared)
              << fmt::format("V5: fastest water front {:.2f} m/s against Ritter's bound 2 sqrt(g h0) = {:.2f} m/s\n",
                             fastest, 2.0 * std::sqrt(9.81 * 0.1));
    if (const char* keep = std::getenv("SABO_VALIDATION_OUT")) {
        fs::create_directories(keep);
        std::ofstream(fs::path(keep) / "v5_two_phase.csv") << table.str();
    }
    CHECK(compared >= 10);
    CHECK(massKept);
    CHECK(grainsInside);
    CHECK(grainsBehind);          // the grains do not outrun the water that carries them
    CHECK(grainFrontEnd > gate);  // but the surge carries them past the gate
}
