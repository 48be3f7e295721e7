// V1 (docs/validation.md): a 2D water column H = 1 m at rest in a box, the shipped case
// data/cases/hydrostatic2d/case.toml run through `pipeline simulate` as it is. After
// settling the pressure at depth z is rho g z within 2 % below the top two layers (last
// snapshot); the free surface stays within L0/2 of H; the kinetic energy decays (probes);
// the momentum change equals the impulse of gravity and walls (the final checkpoint's
// particles and wall impulse); mass is kept and no particle leaves the box (every snapshot).
#include <catch2/catch.hpp>

#include <cmath>
#include <fmt/format.h>
#include <iostream>
#include <map>
#include <sstream>

#include "PipelineRun.hpp"
#include "TestSupport.hpp"
#include "solver/io/Checkpoint.hpp"
#include "solver/io/Snapshot.hpp"

using namespace sabo;
using namespace sabo::test::run;
namespace fs = std::filesystem;

namespace {
// probes.csv as columns by header name.
std::map<std::string, std::vector<double>> readProbes(const fs::path& file) {
    std::istringstream in(readText(file));
    std::string line, cell;
    std::getline(in, line);
    std::vector<std::string> names;
    for (std::istringstream h(line); std::getline(h, cell, ',');) names.push_back(cell);
    std::map<std::string, std::vector<double>> cols;
    while (std::getline(in, line)) {
        std::istringstream row(line);
        for (std::size_t k = 0; k < names.size() && std::getline(row, cell, ','); ++k)
            cols[names[k]].push_back(names[k] == "dt_criterion" ? 0.0 : std::stod(cell));
    }
    return cols;
}
}  // namespace

TEST_CASE("V1 hydrostatic column: pressure within 2% of rho g z", "[validation][V1]") {
    test::ScratchDir dir("v1");
    const double H = 1.0, W = 0.5, L0 = H / 40.0, g = 9.81, rho0 = 1000.0;
    const Run r = simulate(test::sourceDir() / "data/cases/hydrostatic2d/case.toml", dir / "run", {});
    INFO(r.log);
    REQUIRE(r.exitCode == 0);

    const std::vector<solver::io::Snapshot> snaps = particleSnapshots(dir / "run/simulate");
    REQUIRE(snaps.size() >= 2);
    auto massOf = [](const solver::Particles& P) {
        double m = 0;
        for (double mi : P.m) m += mi;
        return m;
    };
    const double mass0 = massOf(snaps.front().particles);
    bool escaped = false;
    for (const auto& s : snaps)
        for (const auto& x : s.particles.x) escaped |= x.x() < 0 || x.x() > W || x.z() < 0;
    const solver::Particles& P = snaps.back().particles;
    const double t = snaps.back().time;

    // Layer means of pressure against rho0 g depth (depth from the initial surface H).
    std::map<long, std::pair<double, int>> layers;
    double zTop = 0;
    for (std::size_t i = 0; i < P.size(); ++i) {
        const long k = std::lround(P.x[i].z() / L0 - 0.5);
        layers[k].first += P.p[i];
        layers[k].second += 1;
        zTop = std::max(zTop, P.x[i].z());
    }
    double worst = 0;
    for (const auto& [k, sum] : layers) {
        const double depth = H - (k + 0.5) * L0;
        if (depth < 2.0 * L0) continue;  // top two layers excluded (docs/validation.md)
        const double pm = sum.first / sum.second, pe = rho0 * g * depth;
        worst = std::max(worst, std::abs(pm - pe) / pe);
    }
    const double surface = zTop + 0.5 * L0;

    // Kinetic energy averaged over the first and the last third of the run (probes; a
    // single row would catch a random phase of the start's acoustic ringing).
    auto probes = readProbes(dir / "run/simulate/probes.csv");
    const auto& time = probes.at("time_s");
    REQUIRE(time.size() > 10);
    double keFirst = 0, keLast = 0;
    int nFirst = 0, nLast = 0;
    for (std::size_t k = 0; k < time.size(); ++k) {
        const double ke = probes.at("kinetic_energy_J")[k];
        if (time[k] > 0 && time[k] < t / 3) keFirst += ke, ++nFirst;
        if (time[k] > 2 * t / 3) keLast += ke, ++nLast;
    }
    keFirst /= nFirst;
    keLast /= nLast;
    // Momentum against the impulse of gravity and walls: the final checkpoint holds the
    // exact wall impulse (the probes' mean forces sample it once per step, not per kick).
    // The column starts at rest.
    solver::Particles end;
    const auto cp = solver::io::readCheckpoint(dir / "run/simulate/checkpoint.h5", end);
    REQUIRE(cp.state.time == t);
    solver::Vec3 p = solver::Vec3::Zero();
    for (std::size_t i = 0; i < end.size(); ++i) p += end.m[i] * end.v[i];
    const double residual = (p - (mass0 * solver::Vec3(0, 0, -g) * t + cp.state.wallImpulse)).norm();
    std::cout << fmt::format("V1 hydrostatic (data/cases/hydrostatic2d/case.toml, 2D, {} particles, L0 = {} m, {} "
                             "steps): max layer pressure error {:.3f} %, free surface {:.6f} m (H = {}), mean KE "
                             "first/last third {:.3g} / {:.3g} J/m, momentum residual {:.3g} N s/m of weight impulse "
                             "{:.0f} N s/m\n",
                             P.size(), L0, snaps.back().step, 100 * worst, surface, H, keFirst, keLast, residual,
                             mass0 * g * t);
    CHECK(worst < 0.02);
    CHECK(std::abs(surface - H) < 0.5 * L0);
    CHECK(keLast < keFirst);
    CHECK(keLast < 1e-6 * mass0 * g * H);  // no spurious jets: ~0.1 mm/s rms
    CHECK(massOf(P) == mass0);
    CHECK(residual < 1e-9 * mass0 * g * t);
    CHECK_FALSE(escaped);
}
