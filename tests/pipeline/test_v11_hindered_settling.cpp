// V11 (docs/validation.md): hindered settling of a uniform suspension, through
// `pipeline simulate` on data/validation/hindered_settling/case.toml (the locally averaged
// coupling with Di Felice's drag), at fluid fraction eps = 0.6, 0.7, 0.8, 0.9. The tank is
// sized for each eps to a whole number of lattice cells (as the case file is for 0.7).
// Reference: Richardson & Zaki (1954), v = v_t eps^n, n from the single grain's Reynolds
// number at v_t (docs/physics.md 4b), v_t the terminal speed of one grain under the same drag
// (Di Felice's C_d at eps = 1, Dallavalle's (0.63 + 4.8 / sqrt(Re))^2), computed here.
// Measured: the settling velocity relative to the mixture's volume flux,
//   v_s - j = eps (v_s - u_f),   j = eps u_f + (1 - eps) v_s,
// with v_s the mean vertical velocity of the grains and u_f the volume-weighted mean of the
// fluid's in the middle of the suspension (the middle half across, 30-70 % of its height),
// averaged over the snapshots of 0.02-0.1 s. In a closed tank j is zero on average, but a
// weakly compressible fluid lets the whole column bounce on its compressibility once the
// grains' weight comes on at t = 0 (its quarter-wave period 4 H / c0, about 20 ms; the
// grains and the fluid move together in it, at up to 10 mm/s, several times the settling
// speed at eps 0.6): relative to j that bounce cancels, and what is left is the
// settling Richardson & Zaki describe. Tolerance 10 % (VALIDATION.md V11).
// SABO_V11_SET="key=value;key=value" adds --set options (the other coupling settings for
// docs/validation.md's table: scripts/v11-hindered-settling); the tolerance still applies.
#include <catch2/catch.hpp>

#include <cmath>
#include <fmt/format.h>
#include <iostream>
#include <numbers>

#include "PipelineRun.hpp"
#include "TestSupport.hpp"
#include "solver/dem/Grains.hpp"

using namespace sabo;
using namespace sabo::test::run;
namespace fs = std::filesystem;

namespace {

constexpr double d = 0.003, rhoS = 2500.0, rhoF = 1000.0, mu = 0.5, g = 9.81;

// Terminal speed of one sphere under Dallavalle's C_d (Di Felice's drag at eps = 1), m/s.
double terminalSpeed() {
    double v = (rhoS - rhoF) * g * d * d / (18.0 * mu);  // Stokes
    for (int k = 0; k < 100; ++k) {  // fixed point of 1/2 C_d rho A v^2 = (rho_s - rho_f) V g
        const double re = rhoF * v * d / mu, cd = std::pow(0.63 + 4.8 / std::sqrt(re), 2);
        v = std::sqrt((rhoS - rhoF) * g * (std::numbers::pi * d * d * d / 6.0) /
                      (0.5 * cd * rhoF * std::numbers::pi * d * d / 4.0));
    }
    return v;
}

double richardsonZakiExponent(double re) {
    if (re < 0.2) return 4.65;
    if (re < 1.0) return 4.35 * std::pow(re, -0.03);
    if (re < 500.0) return 4.45 * std::pow(re, -0.1);
    return 2.39;
}

void hinderedSettling(double eps) {
    test::ScratchDir dir(fmt::format("v11_{:.1f}", eps));
    const fs::path file = test::sourceDir() / "data/validation/hindered_settling/case.toml";
    // The lattice of the case at this eps, and a tank of whole cells around it (~36 x 36 mm,
    // 47 mm of suspension; L0 the nearest to 3 mm that fits the width).
    const double s = std::cbrt(solver::dem::sphereVolume(0.5 * d) / (1.0 - eps));
    const int across = int(std::lround(0.036 / s)), up = int(std::lround(0.048 / s));
    const double W = across * s, H = up * s, L0 = W / std::lround(W / 0.003);
    const std::vector<std::string> args = {
        "simulate", "--case", file.string(), "--out", (dir / "out").string(), "--threads", "1",
        "--set", fmt::format("grains[0].porosity={}", eps),
        "--set", fmt::format("grains[0].max=[{0},{0},{1}]", W, H),
        "--set", fmt::format("fluid[0].max=[{0},{0},{1}]", W, H + 2.0 * L0),
        "--set", fmt::format("rigid[0].max=[{0},{0},0.08]", W),
        "--set", fmt::format("simulate.particle_spacing={}", L0)};
    std::vector<std::string> all = args;
    const std::string extra = env("SABO_V11_SET", "");
    for (std::size_t b = 0; b < extra.size();) {
        const std::size_t e = std::min(extra.find(';', b), extra.size());
        if (e > b) all.insert(all.end(), {"--set", extra.substr(b, e - b)});
        b = e + 1;
    }
    const Run r = finish(start(all, dir / "v11.log"), dir / "v11.log", 600);
    INFO(r.log);
    REQUIRE(r.exitCode == 0);

    const double lo = 0.25 * W, hi = 0.75 * W, zLo = 0.3 * H, zHi = 0.7 * H;
    auto inside = [&](const solver::Vec3& x) {
        return x.x() > lo && x.x() < hi && x.y() > lo && x.y() < hi && x.z() > zLo && x.z() < zHi;
    };
    const auto fluid = particleSnapshots(dir / "out/simulate");
    const auto grains = grainSnapshots(dir / "out/simulate");
    REQUIRE(fluid.size() == grains.size());
    std::vector<double> samples;
    int grainsSeen = 0;
    for (std::size_t k = 0; k < fluid.size(); ++k) {
        if (fluid[k].time < 0.02 - 1e-9) continue;
        double vs = 0, n = 0, uf = 0, vol = 0;
        const auto& G = grains[k].grains;
        for (std::size_t i = 0; i < G.size(); ++i)
            if (inside(G.x[i])) vs += G.v[i].z(), n += 1;
        const auto& P = fluid[k].particles;
        for (std::size_t a = 0; a < P.size(); ++a)
            if (inside(P.x[a])) uf += fluid[k].volume[a] * P.v[a].z(), vol += fluid[k].volume[a];
        REQUIRE(n > 0);
        REQUIRE(vol > 0);
        grainsSeen = int(n);
        samples.push_back(-eps * (vs / n - uf / vol));  // settling: downwards positive
    }
    REQUIRE(samples.size() >= 20);
    double mean = 0, var = 0;
    for (double v : samples) mean += v / samples.size();
    for (double v : samples) var += (v - mean) * (v - mean) / samples.size();
    const double vt = terminalSpeed(), re = rhoF * vt * d / mu, n = richardsonZakiExponent(re);
    const double reference = vt * std::pow(eps, n), error = mean / reference - 1.0;
    std::cout << fmt::format(
        "V11 hindered settling, eps {:.1f} (lattice {:.2f} mm, tank {:.1f} x {:.1f} mm, {} grains in the middle): "
        "v_t {:.2f} mm/s (Re {:.3f}, n {:.2f}), Richardson-Zaki {:.3f} mm/s, measured {:.3f} mm/s (snapshot "
        "scatter {:.3f}, {} snapshots over 0.02-0.1 s): error {:+.1f} %{}\n",
        eps, 1e3 * s, 1e3 * W, 1e3 * H, grainsSeen, 1e3 * vt, re, n, 1e3 * reference, 1e3 * mean,
        1e3 * std::sqrt(var), samples.size(), 100.0 * error, extra.empty() ? "" : " (with " + extra + ")");
    CHECK(std::abs(error) < 0.10);
}

}  // namespace

TEST_CASE("V11: hindered settling at eps 0.6 (Richardson & Zaki)", "[validation][V11]") { hinderedSettling(0.6); }
TEST_CASE("V11: hindered settling at eps 0.7 (Richardson & Zaki)", "[validation][V11]") { hinderedSettling(0.7); }
TEST_CASE("V11: hindered settling at eps 0.8 (Richardson & Zaki)", "[validation][V11]") { hinderedSettling(0.8); }
TEST_CASE("V11: hindered settling at eps 0.9 (Richardson & Zaki)", "[validation][V11]") { hinderedSettling(0.9); }

TEST_CASE("V11 case: bad coupling settings exit 2 naming the key and the value", "[simulate][V11]") {
    test::ScratchDir dir("v11_bad");
    const fs::path file = test::sourceDir() / "data/validation/hindered_settling/case.toml";
    const std::vector<std::pair<std::string, std::vector<std::string>>> cases = {
        {"coupling.model=\"bogus\"", {"coupling.model = \"bogus\"", "drag_buoyancy, locally_averaged"}},
        {"coupling.drag_law=\"stokes\"", {"coupling.drag_law = \"stokes\"", "ergun_wen_yu, di_felice"}},
        {"coupling.porosity_min=0", {"coupling.porosity_min = 0", "(0, 1)"}},
        {"coupling.porosity_min=1.5", {"coupling.porosity_min = 1.5", "(0, 1)"}},
        {"simulate.delta_sph=0.1", {"hindered_settling/case.toml", "simulate.delta_sph = 0.1", "locally_averaged"}},
    };
    int k = 0;
    for (const auto& [set, expected] : cases) {
        const fs::path out = dir / fmt::format("bad{}", k++);
        const Run r = simulate(file, out, {"--set", set});
        INFO(set << "\n" << r.log);
        CHECK(r.exitCode == 2);
        for (const auto& e : expected) CHECK(r.log.find(e) != std::string::npos);
        CHECK_FALSE(fs::exists(out / "simulate"));
    }
}
