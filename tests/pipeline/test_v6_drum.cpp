// V6 (docs/validation.md): liquid-solid flow in a rotating drum
// (data/validation/rotating_drum, a 12 mm slice), run through `pipeline simulate`.
// Reports the grain bed's height (vertical extent) and width (horizontal chord), mm,
// averaged over the snapshots of the second half of the run (quasi-steady once the drum
// has turned a while); a run of two revolutions or more (the report runs) averages each
// revolution instead and reports the last, with the change from the one before as the
// scatter between revolutions. Bed extents use the 1% and 99% quantiles of the grain centres
// plus the radius, so a few grains thrown off the bed do not set them.
// The test runs case A, eta_df 0.2, for 0.3 s at L0 4 mm and checks what a rotating
// drum must do: the bed is dragged up the rising wall (its centroid moves to that side,
// its surface tilts so the bed gets taller than its flat start) and no grain leaves
// the drum. The report run (scripts/v6-rotating-drum) sets
//   SABO_V6_ETA (eta_df), SABO_V6_CASE (A or B), SABO_V6_END (s), SABO_V6_L0 (m),
//   SABO_V6_MODEL (coupling.model; the case's when unset)
// and SABO_VALIDATION_OUT=DIR to append a row to DIR/v6_drum.csv and write the last bed
// to DIR/v6_bed_<case>_<eta>.csv.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fmt/format.h>
#include <fstream>
#include <iostream>

#include "PipelineRun.hpp"
#include "TestSupport.hpp"
#include "solver/io/GrainSnapshot.hpp"

using namespace sabo;
using namespace sabo::test::run;
namespace fs = std::filesystem;

namespace {


struct Bed {
    double height, width, xMean, zMean;  // m
};
Bed bedOf(const solver::dem::Grains& G) {
    std::vector<double> x, z;
    for (const auto& p : G.x) x.push_back(p.x()), z.push_back(p.z());
    const double r = G.radius.front();
    double xm = 0, zm = 0;
    for (std::size_t k = 0; k < x.size(); ++k) xm += x[k] / double(x.size()), zm += z[k] / double(z.size());
    return {quantile(z, 0.99) - quantile(z, 0.01) + 2 * r, quantile(x, 0.99) - quantile(x, 0.01) + 2 * r, xm, zm};
}

}  // namespace

TEST_CASE("V6: rotating drum -- grain bed height and width", "[validation][V6]") {
    test::ScratchDir dir("v6");
    const fs::path file = test::sourceDir() / "data/validation/rotating_drum/case.toml";
    const std::string eta = env("SABO_V6_ETA", "0.2"), which = env("SABO_V6_CASE", "A");
    const std::string end = env("SABO_V6_END", "0.3"), L0 = env("SABO_V6_L0", "0.004");
    const double R = 0.05;
    std::vector<std::string> args = {"simulate", "--case", file.string(), "--out", (dir / "out").string(),
                                     "--threads", "1", "--set", "grain_material[0].eta_df=" + eta,
                                     "--set", "simulate.end_time=" + end, "--set", "simulate.particle_spacing=" + L0,
                                     "--set", "simulate.output_interval=0.05"};
    const std::string model = env("SABO_V6_MODEL", "");
    if (!model.empty()) args.insert(args.end(), {"--set", "coupling.model=\"" + model + "\""});
    REQUIRE((which == "A" || which == "B"));
    if (which == "B") args.insert(args.end(), {"--set", "grains[0].max=[0.05, 0.012, -0.022]"});
    const Run r = finish(start(args, dir / "v6.log"), dir / "v6.log", int(3600 * std::max(1.0, 4.0 * std::stod(end))));
    INFO(r.log);
    REQUIRE(r.exitCode == 0);

    const std::vector<solver::io::GrainSnapshot> snaps = grainSnapshots(dir / "out/simulate");
    REQUIRE(snaps.size() >= 3);
    const Bed start0 = bedOf(snaps.front().grains);
    const double tEnd = snaps.back().time;
    double height = 0, width = 0, xMean = 0;
    int n = 0;
    bool inside = true;
    for (const auto& s : snaps) {
        for (std::size_t k = 0; k < s.grains.size(); ++k) {
            const auto& p = s.grains.x[k];
            inside &= std::hypot(p.x(), p.z()) < R && p.y() > 0 && p.y() < 0.012;
        }
        if (s.time < 0.5 * tEnd) continue;
        const Bed b = bedOf(s.grains);
        height += b.height, width += b.width, xMean += b.xMean;
        ++n;
    }
    height /= n, width /= n, xMean /= n;
    // Per revolution (10.68 rad/s: 0.588 s), once there are two.
    const double period = 2.0 * M_PI / 10.68;
    const int revolutions = int(std::floor(tEnd / period + 1e-9));
    std::vector<Bed> perRev(std::max(revolutions, 0), Bed{0, 0, 0, 0});
    std::vector<int> perRevCount(perRev.size(), 0);
    for (const auto& s : snaps) {
        const int rev = int(std::floor(s.time / period));
        if (s.time <= 0 || rev >= revolutions) continue;
        const Bed b = bedOf(s.grains);
        perRev[rev].height += b.height, perRev[rev].width += b.width, perRev[rev].xMean += b.xMean;
        ++perRevCount[rev];
    }
    for (std::size_t k = 0; k < perRev.size(); ++k)
        if (perRevCount[k] > 0)
            perRev[k] = {perRev[k].height / perRevCount[k], perRev[k].width / perRevCount[k], perRev[k].xMean / perRevCount[k], 0};
    double heightScatter = NAN, widthScatter = NAN;
    std::string revText;
    if (revolutions >= 2) {
        const Bed &last = perRev[revolutions - 1], &before = perRev[revolutions - 2];
        height = last.height, width = last.width, xMean = last.xMean, n = perRevCount[revolutions - 1];
        heightScatter = std::abs(last.height - before.height), widthScatter = std::abs(last.width - before.width);
        for (int k = 0; k < revolutions; ++k)
            revText += fmt::format("{}{:.1f} x {:.1f}", k ? ", " : "", 1e3 * perRev[k].height, 1e3 * perRev[k].width);
        revText = fmt::format("; by revolution (height x width, mm): {}; last revolution averaged, scatter to the one "
                              "before {:.1f} / {:.1f} mm",
                              revText, 1e3 * heightScatter, 1e3 * widthScatter);
    }
    std::cout << fmt::format("V6 case {} eta_df {}{} (L0 {} m, {} grains, {:.2f} s, {} snapshots averaged{}):"
                             " bed height {:.1f} mm, width {:.1f} mm (start {:.1f} x {:.1f} mm), centroid x {:.1f} mm{}\n",
                             which, eta, model.empty() ? "" : " " + model, L0, snaps.front().grains.size(), tEnd, n,
                             revolutions >= 2 ? "" : fmt::format(" from t = {:.2f} s", 0.5 * tEnd), 1e3 * height,
                             1e3 * width, 1e3 * start0.height, 1e3 * start0.width, 1e3 * xMean, revText);
    if (const char* keep = std::getenv("SABO_VALIDATION_OUT")) {
        fs::create_directories(keep);
        const fs::path table = fs::path(keep) / "v6_drum.csv";
        const bool fresh = !fs::exists(table);
        std::ofstream out(table, std::ios::app);
        if (fresh)
            out << "case,eta_df,L0_m,end_s,grains,height_mm,width_mm,centroid_x_mm,model,revolutions,"
                   "height_scatter_mm,width_scatter_mm\n";
        out << fmt::format("{},{},{},{},{},{:.2f},{:.2f},{:.2f},{},{},{:.2f},{:.2f}\n", which, eta, L0, end,
                           snaps.front().grains.size(), 1e3 * height, 1e3 * width, 1e3 * xMean,
                           model.empty() ? "case" : model, revolutions, 1e3 * heightScatter, 1e3 * widthScatter);
        std::ofstream bed(fs::path(keep) / fmt::format("v6_bed_{}_{}{}.csv", which, eta, model.empty() ? "" : "_" + model));
        bed << "x_m,z_m,radius_m\n";
        const auto& G = snaps.back().grains;
        for (std::size_t k = 0; k < G.size(); ++k)
            bed << fmt::format("{:.5f},{:.5f},{:.5f}\n", G.x[k].x(), G.x[k].z(), G.radius[k]);
    }
    CHECK(inside);
    // omega along +y: the wall at x = -R moves up, so the bed rides up the x < 0 side.
    CHECK(xMean < start0.xMean - 0.002);
    CHECK(height > start0.height);
}
