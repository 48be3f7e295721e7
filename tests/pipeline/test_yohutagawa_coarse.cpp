// The Yohutagawa case end to end at a coarse resolution (issue 5, "Speed": a coarse
// version of the case runs in the test suite in under 5 minutes and checks invariants):
// build-terrain on the real points (2 m cells, 4 m mesh), simulate the slurry at L0 = 2 m
// with the grains at 3 m for the first 66 s of the flow, then analyse. Invariants: mass
// and count of slurry and grains in the run plus what has left it through the outflow
// boundary (the terrain's footprint; snapshot attributes) equal what was released, in
// every snapshot; no slurry particle or grain centre below the terrain mesh (the lowered
// bed under the sediment zone) nor off it; grains entrained (some left the sediment zone); the flow reaches the check dam
// (front past chainage 750 m, a force on the dam) and the run survives the impact; analyse
// reads the run. The physics parameters are the case file's own: only resolution and
// times change.
#include "PipelineRun.hpp"
#include "TestSupport.hpp"
#include "pipeline/rigid/Surfaces.hpp"
#include "pipeline/simulate/TerrainCase.hpp"
#include "solver/io/GrainSnapshot.hpp"
#include "solver/io/Snapshot.hpp"

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <limits>
#include <sstream>

using namespace sabo;
using namespace sabo::test::run;
namespace fs = std::filesystem;

namespace {

// Elevation of a heightfield-like triangle mesh at plan point (x, y): the triangle whose
// plan projection holds it (brute force); NaN off the mesh.
class MeshElevation {
public:
    explicit MeshElevation(const solver::TriangleSurface& s) : s_(s) {}
    double at(double x, double y) const {
        for (const auto& t : s_.triangles) {
            const auto &a = s_.nodes[t[0]], &b = s_.nodes[t[1]], &c = s_.nodes[t[2]];
            const double d = (b.y() - c.y()) * (a.x() - c.x()) + (c.x() - b.x()) * (a.y() - c.y());
            if (d == 0) continue;
            const double l1 = ((b.y() - c.y()) * (x - c.x()) + (c.x() - b.x()) * (y - c.y())) / d;
            const double l2 = ((c.y() - a.y()) * (x - c.x()) + (a.x() - c.x()) * (y - c.y())) / d;
            const double l3 = 1 - l1 - l2;
            const double e = -1e-12;
            if (l1 >= e && l2 >= e && l3 >= e) return l1 * a.z() + l2 * b.z() + l3 * c.z();
        }
        return std::numeric_limits<double>::quiet_NaN();
    }

private:
    const solver::TriangleSurface& s_;
};

std::vector<fs::path> files(const fs::path& dir, const std::string& prefix) {
    std::vector<fs::path> out;
    for (const auto& e : fs::directory_iterator(dir))
        if (e.path().filename().string().rfind(prefix, 0) == 0) out.push_back(e.path());
    std::sort(out.begin(), out.end());
    return out;
}

// probes.csv column `name` as numbers.
std::vector<double> column(const fs::path& csv, const std::string& name) {
    std::istringstream in(readText(csv));
    std::string line;
    std::getline(in, line);
    std::vector<std::string> names;
    std::istringstream header(line);
    for (std::string c; std::getline(header, c, ',');) names.push_back(c);
    const auto it = std::find(names.begin(), names.end(), name);
    REQUIRE(it != names.end());
    const auto k = static_cast<std::size_t>(it - names.begin());
    std::vector<double> v;
    while (std::getline(in, line)) {
        std::istringstream r(line);
        std::string c;
        for (std::size_t i = 0; i <= k; ++i) std::getline(r, c, ',');
        v.push_back(std::stod(c));
    }
    return v;
}

}  // namespace

TEST_CASE("Yohutagawa, coarse, end to end: mass kept, nothing below the terrain, grains entrained, the flow reaches the check dam",
          "[yohutagawa][e2e]") {
    test::ScratchDir dir("yohutagawa-coarse");
    const fs::path caseFile = test::sourceDir() / "data/yohutagawa/case.toml";
    const fs::path out = dir / "run";
    const std::string base = "--case " + caseFile.string() + " --out " + out.string();
    {
        const Run r = finish(start({"build-terrain", "--case", caseFile.string(), "--out", out.string(), "--set",
                                    "terrain.cell_size=2", "--set", "mesh.edge_length=4", "--set",
                                    "mesh.far_edge_length=12", "--set", "mesh.structure_edge_length=2", "--threads", "2"},
                                   dir / "bt.log"),
                             dir / "bt.log");
        INFO(r.log);
        REQUIRE(r.exitCode == 0);
    }
    // The front reaches the dam (chainage ~750 m) at ~61 s at this resolution.
    constexpr double L0 = 2.0, endTime = 66.0;
    const std::vector<std::string> coarse = {"--set", "simulate.particle_spacing=2", "--set", "seeding.grain_spacing=3",
                                             "--set", "simulate.end_time=66", "--set", "simulate.output_interval=6",
                                             "--set", "simulate.probe_interval=1", "--set", "simulate.checkpoint_interval=66"};
    std::vector<std::string> args = {"simulate", "--case", caseFile.string(), "--out", out.string(), "--threads", "2"};
    args.insert(args.end(), coarse.begin(), coarse.end());
    const auto t0 = std::chrono::steady_clock::now();
    const Run sim = finish(start(args, dir / "sim.log"), dir / "sim.log", 420);
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    INFO(sim.log);
    REQUIRE(sim.exitCode == 0);
    const fs::path run = out / "simulate";
    const auto summary = nlohmann::json::parse(readText(run / "summary.json"));

    // Mass and count of slurry and grains, every snapshot; nothing below or off the terrain.
    TerrainCaseOptions o;
    o.particleSpacing = L0;
    o.grainSpacing = 3.0;
    const TerrainCase tc = loadTerrainCase(out, o);
    const solver::TriangleSurface terrain = meshPart(tc.walls, tc.walls.partIndex("terrain"), "terrain", "test");
    const MeshElevation ground(terrain);
    const auto particleFiles = files(run / "snapshots", "particles_"), grainFiles = files(run / "snapshots", "grains_");
    REQUIRE(particleFiles.size() >= 2);
    REQUIRE(grainFiles.size() == particleFiles.size());
    double slurryMass0 = -1, grainMass0 = -1;
    double deepest = -std::numeric_limits<double>::infinity(), deepestGrain = deepest;  // m, surface minus centre
    std::size_t off = 0, n0 = 0, g0 = 0;
    std::int64_t outflow = 0;  // particles and grains that left the model by the last snapshot
    for (std::size_t k = 0; k < particleFiles.size(); ++k) {
        const auto snap = solver::io::readSnapshot(particleFiles[k]);
        const auto grainSnap = solver::io::readGrainSnapshot(grainFiles[k]);
        const auto& s = snap.particles;
        const auto& g = grainSnap.grains;
        double ms = snap.outflow.mass, mg = grainSnap.outflow.mass;  // in the run + left it
        for (std::size_t i = 0; i < s.size(); ++i) {
            ms += s.m[i];
            const double z = ground.at(s.x[i].x(), s.x[i].y());
            if (std::isnan(z)) ++off;
            else deepest = std::max(deepest, z - s.x[i].z());
        }
        for (std::size_t i = 0; i < g.size(); ++i) {
            mg += g.m[i];
            const double z = ground.at(g.x[i].x(), g.x[i].y());
            if (std::isnan(z)) ++off;
            else deepestGrain = std::max(deepestGrain, z - g.x[i].z());
        }
        if (k == 0) slurryMass0 = ms, grainMass0 = mg, n0 = s.size(), g0 = g.size();
        CHECK(s.size() + std::size_t(snap.outflow.count) == n0);
        CHECK(g.size() + std::size_t(grainSnap.outflow.count) == g0);
        outflow = snap.outflow.count + grainSnap.outflow.count;
        CHECK(ms == Approx(slurryMass0).epsilon(1e-12));
        CHECK(mg == Approx(grainMass0).epsilon(1e-12));
    }
    auto peakForce = [&](const std::string& part) {
        double peak = 0;
        for (const std::string phase : {"slurry", "debris"}) {
            const auto fx = column(run / "probes.csv", part + "_" + phase + "_fx_N"),
                       fy = column(run / "probes.csv", part + "_" + phase + "_fy_N"),
                       fz = column(run / "probes.csv", part + "_" + phase + "_fz_N");
            for (std::size_t i = 0; i < fx.size(); ++i) peak = std::max(peak, std::sqrt(fx[i] * fx[i] + fy[i] * fy[i] + fz[i] * fz[i]));
        }
        return peak;
    };
    const double damForce = peakForce("check_dam");
    const auto left = column(run / "probes.csv", "grains_left_sediment");
    const auto front = column(run / "probes.csv", "front_chainage_m");
    std::cout << "Yohutagawa coarse: " << n0 << " SPH + " << g0 << " grains to t = " << summary["end_time_s"]
              << " s in " << summary["steps"] << " steps, " << wall << " s wall (2 threads); deepest below the terrain "
              << deepest << " m (slurry centres), " << deepestGrain << " m (grain centres); " << off
              << " off the mesh; " << outflow << " left through the outflow boundary; grains outside the sediment zone at the end " << left.back() << " (most " << *std::max_element(left.begin(), left.end()) << ") of " << g0 << "; front "
              << front.front() << " -> " << front.back() << " m; peak force on the check dam " << damForce
              << " N; max speed " << summary["max_speed_m_s"] << " m/s\n";
    CHECK(off == 0);
    // Centres stay above the terrain: contact acts at L0/2 (SPH) and R (grains) from it, so
    // a centre below the surface has gone through it.
    CHECK(deepest < 0);
    CHECK(deepestGrain < 0);
    CHECK(*std::max_element(left.begin(), left.end()) > 0);
    // From the source (chainage ~110 m) down the valley to the check dam (750 m), which
    // the flow then pushes on.
    CHECK(front.front() < 200.0);
    CHECK(*std::max_element(front.begin(), front.end()) > 750.0);
    CHECK(damForce > 0.0);
    CHECK(summary["end_time_s"].get<double>() == Approx(endTime).margin(0.01));

    // analyse reads the run.
    const Run a = finish(start({"analyse", "--case", caseFile.string(), "--out", out.string()}, dir / "an.log"),
                         dir / "an.log");
    INFO(a.log);
    CHECK(a.exitCode == 0);
    CHECK(fs::exists(out / "analyse" / "report.md"));
}
