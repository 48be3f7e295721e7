// V2 (docs/validation.md): dam break on a dry bed, run through `pipeline simulate` from the
// case files a user runs: data/cases/dambreak2d/case.toml (Martin & Moyce, a = 2.25 in),
// data/validation/dambreak_martin_moyce/case_a1.125in.toml, data/validation/
// dambreak_koshizuka_oka/case.toml and data/validation/dambreak3d/case.toml. Only the end
// time (T = 3.1) and the snapshot interval are set from here. Surge front
// Z = (x_front + L0/2)/a against T = t sqrt(2 g / a), compared with Martin & Moyce (1952) and
// Koshizuka & Oka (1996): RMS of the relative error over T <= 3 within 10 %.
// Weak compressibility: the shipped 2D case at c0 = 10 and 20 x sqrt(2 g H) (alpha halved
// with it, --set) gives the same front within 2 %.
#include <catch2/catch.hpp>

#include <cmath>
#include <fmt/format.h>
#include <iostream>

#include "FrontCurve.hpp"
#include "PipelineRun.hpp"
#include "TestSupport.hpp"
#include "solver/io/Snapshot.hpp"

using namespace sabo;
using namespace sabo::test::run;
namespace fs = std::filesystem;

namespace {
constexpr double inch = 0.0254, g = 9.81, tMax = 3.0;

struct FrontRun {
    std::vector<solver::io::Snapshot> snapshots;
    test::Curve front;
    std::size_t particles = 0;
};

// Runs `file` (repository-relative) to T = 3.1 with a snapshot every dT = 0.05, then reads
// its front; a is the column width, L0 the case's particle spacing.
FrontRun runFront(const test::ScratchDir& dir, const std::string& name, const std::string& file, double a, double L0,
                  std::vector<std::string> extra = {}) {
    const double timeScale = std::sqrt(2.0 * g / a), interval = 0.05 / timeScale;
    std::vector<std::string> sets = {"--set", fmt::format("simulate.end_time={:.6g}", (tMax + 0.1) / timeScale),
                                     "--set", fmt::format("simulate.output_interval={:.6g}", interval),
                                     "--set", fmt::format("simulate.probe_interval={:.6g}", interval)};
    sets.insert(sets.end(), extra.begin(), extra.end());
    const Run r = simulate(test::sourceDir() / file, dir / name, sets);
    INFO(r.log);
    REQUIRE(r.exitCode == 0);
    FrontRun f;
    f.snapshots = particleSnapshots(dir / name / "simulate");
    REQUIRE(!f.snapshots.empty());
    f.front = test::frontOf(f.snapshots, a, L0);
    f.particles = f.snapshots.front().particles.size();
    return f;
}

const char* const mm225 = "data/validation/dambreak_martin_moyce/front_a2.25in.csv";
const char* const ko = "data/validation/dambreak_koshizuka_oka/front.csv";
}  // namespace

TEST_CASE("V2 2D dam break front against Martin & Moyce and Koshizuka & Oka", "[validation][V2]") {
    test::ScratchDir dir("v2");
    struct Case {
        const char* name;
        const char* file;
        double a, L0;
        const char* data;
    };
    const Case cases[] = {
        {"Martin & Moyce a = 2.25 in", "data/cases/dambreak2d/case.toml", 2.25 * inch, 2.25 * inch / 20, mm225},
        {"Martin & Moyce a = 1.125 in", "data/validation/dambreak_martin_moyce/case_a1.125in.toml", 1.125 * inch,
         1.125 * inch / 20, "data/validation/dambreak_martin_moyce/front_a1.125in.csv"},
        {"Koshizuka & Oka L = 0.146 m", "data/validation/dambreak_koshizuka_oka/case.toml", 0.146, 0.0073, ko},
    };
    int k = 0;
    for (const Case& c : cases) {
        const FrontRun f = runFront(dir, fmt::format("run{}", k++), c.file, c.a, c.L0);
        const double rms = test::frontRmsError(f.front, test::readCurve(c.data), tMax);
        std::cout << fmt::format("V2 2D dam break ({}, {} particles), {}: RMS front error over T <= 3 = {:.2f} %\n",
                                 c.file, f.particles, c.name, 100 * rms);
        CHECK(rms < 0.10);
    }
}

TEST_CASE("V2 weak compressibility: c0 = 10 and 20 x the velocity scale give the same front", "[validation][V2]") {
    // Monaghan's viscosity scales with c (nu_AV = alpha c h / 8 in 2D), so alpha c0 is held
    // fixed: the comparison then isolates the compressibility of the EOS.
    test::ScratchDir dir("v2c");
    const double a = 2.25 * inch, L0 = a / 20, c0 = 10.0 * std::sqrt(2.0 * g * 2.0 * a);
    const char* file = "data/cases/dambreak2d/case.toml";
    const FrontRun slow = runFront(dir, "slow", file, a, L0);
    const FrontRun fast = runFront(dir, "fast", file, a, L0,
                                   {"--set", fmt::format("material[0].c0={:.6g}", 2 * c0), "--set", "simulate.av_alpha=0.05"});
    double worst = 0;
    for (double T = 0.25; T <= tMax; T += 0.25) {
        const double zSlow = test::interpolate(slow.front.T, slow.front.Z, T);
        const double zFast = test::interpolate(fast.front.T, fast.front.Z, T);
        worst = std::max(worst, std::abs(zSlow - zFast) / zFast);
    }
    std::cout << fmt::format("V2 weak compressibility ({}): max front difference c0 = 10 vs 20 x sqrt(2 g H) over "
                             "T <= 3: {:.2f} %\n",
                             file, 100 * worst);
    CHECK(worst < 0.02);
}

TEST_CASE("V2 3D dam break front against Martin & Moyce and Koshizuka & Oka", "[validation][V2]") {
    test::ScratchDir dir("v2-3d");
    const double a = 2.25 * inch, L0 = a / 10;
    const FrontRun f = runFront(dir, "run", "data/validation/dambreak3d/case.toml", a, L0);
    const double mm = test::frontRmsError(f.front, test::readCurve(mm225), tMax);
    const double kk = test::frontRmsError(f.front, test::readCurve(ko), tMax);
    // Mass kept and every particle inside the tank [0, 4a] x [0, a/2] x [0, ...) at every snapshot.
    double mass0 = -1, mass = 0;
    bool escaped = false;
    for (const auto& s : f.snapshots) {
        mass = 0;
        for (std::size_t i = 0; i < s.particles.size(); ++i) {
            const auto& x = s.particles.x[i];
            mass += s.particles.m[i];
            escaped |= x.x() < 0 || x.x() > 4.0 * a || x.y() < 0 || x.y() > 0.5 * a || x.z() < 0;
        }
        if (mass0 < 0) mass0 = mass;
    }
    std::cout << fmt::format("V2 3D dam break (data/validation/dambreak3d/case.toml, {} particles): RMS front error "
                             "over T <= 3: Martin & Moyce 2.25 in {:.2f} %, Koshizuka & Oka {:.2f} %\n",
                             f.particles, 100 * mm, 100 * kk);
    CHECK(mm < 0.10);
    CHECK(kk < 0.10);
    CHECK(mass == mass0);
    CHECK_FALSE(escaped);
}
