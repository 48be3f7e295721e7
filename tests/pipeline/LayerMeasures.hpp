#pragma once
// What the layer benchmarks (V7 Voellmy, V9 yield layer: tests/pipeline/test_v7_voellmy.cpp,
// test_v9_yield_layer.cpp) measure on a run's particle snapshots: the layer's middle, where
// its ends have not thinned it yet or where it is uniform at rest.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fmt/format.h>
#include <fstream>
#include <numeric>
#include <string>
#include <vector>

#include "PipelineRun.hpp"
#include "solver/io/Snapshot.hpp"

namespace sabo::test::layer {

namespace fs = std::filesystem;

// The case run at particle spacing L0 into `out`, --threads 1: its snapshots.
inline std::vector<solver::io::Snapshot> runAt(const fs::path& file, const fs::path& out, double L0) {
    const std::vector<std::string> args = {"simulate", "--case", file.string(), "--out", out.string(), "--threads", "1",
                                           "--set", fmt::format("simulate.particle_spacing={}", L0)};
    const run::Run r = run::finish(run::start(args, out.string() + ".log"), out.string() + ".log", 600);
    INFO(r.log);
    REQUIRE(r.exitCode == 0);
    auto all = run::particleSnapshots(out / "simulate");
    REQUIRE(all.size() > 2);
    return all;
}

// DIR/name when SABO_VALIDATION_OUT=DIR is set, else nothing is written.
inline std::ofstream table(const std::string& name, const std::string& header) {
    std::ofstream f;
    if (const char* dir = std::getenv("SABO_VALIDATION_OUT")) {
        f.open(fs::path(dir) / name);
        f << header << "\n";
    }
    return f;
}

// The particles between the quantiles lo and hi of x (fractions, 0.35 and 0.65 for the
// middle 30 %): their mean x speed, and their depth (their volume over the length they span),
// and the length of the whole layer.
struct Middle {
    double speed, depth, length;
};
inline Middle middle(const solver::io::Snapshot& s, double lo = 0.35, double hi = 0.65) {
    const solver::Particles& P = s.particles;
    std::vector<std::size_t> order(P.size());
    std::iota(order.begin(), order.end(), 0);
    std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return P.x[a].x() < P.x[b].x(); });
    double v = 0, volume = 0;
    const auto first = std::size_t(lo * double(order.size())), last = std::size_t(hi * double(order.size()));
    for (std::size_t k = first; k < last; ++k) v += P.v[order[k]].x(), volume += s.volume[order[k]];
    const double span = P.x[order[last - 1]].x() - P.x[order[first]].x();
    return {v / double(last - first), volume / span, P.x[order.back()].x() - P.x[order.front()].x()};
}

}  // namespace sabo::test::layer
