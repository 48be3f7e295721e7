// Fuzz test of build-terrain's inputs (issue 19): mutated points and zones files of the
// synthetic valley (SyntheticCase) -- byte changes, truncations, numbers replaced by
// extreme, non-finite or malformed values, lines dropped or repeated -- each run through
// `pipeline build-terrain` under a deadline. Every run must end with exit 0 (the file was
// still good) or exit 2 (bad input, named); never a signal, a hang or exit 1. The mutations
// come from a fixed seed: a failure reproduces with its index (printed with the mutation).
// SABO_FUZZ_RUNS sets the count (default 110: 30-45 s beside other tests on two cores, most of
// it the processes' start-up).
#include <catch2/catch.hpp>

#include <fmt/format.h>

#include <algorithm>
#include <cstdlib>
#include <chrono>
#include <iostream>
#include <random>
#include <regex>

#include "PipelineRun.hpp"
#include "SyntheticCase.hpp"
#include "TestSupport.hpp"

using namespace sabo;
using namespace sabo::test::run;
namespace fs = std::filesystem;

namespace {

const std::vector<std::string> kNumbers = {"nan", "inf", "-inf", "1e308", "-1e308", "0", "-0", "1e-300", "",
                                           "abc", "1e6", "-5000", "3141000", "551000", "1,5", "0x10", "1e400"};

struct Mutation {
    std::string text, what;
};

// One mutation of a text file, chosen by rng.
Mutation mutate(const std::string& text, std::mt19937_64& rng) {
    auto pick = [&](std::size_t n) { return std::uniform_int_distribution<std::size_t>(0, n - 1)(rng); };
    std::string t = text;
    switch (pick(5)) {
        case 0: {  // a few bytes changed
            const std::size_t n = 1 + pick(4);
            std::string where;
            for (std::size_t k = 0; k < n; ++k) {
                const std::size_t at = pick(t.size());
                t[at] = static_cast<char>(pick(256));
                where += fmt::format(" {}", at);
            }
            return {t, "bytes changed at" + where};
        }
        case 1: {  // cut short
            const std::size_t at = pick(t.size());
            return {t.substr(0, at), fmt::format("cut at byte {}", at)};
        }
        case 2:
        case 3: {  // a number replaced (reaches the surface and mesh steps when it stays valid)
            static const std::regex number(R"([-+]?\d+\.?\d*(?:[eE][-+]?\d+)?)");
            std::vector<std::pair<std::size_t, std::size_t>> spans;
            for (auto it = std::sregex_iterator(t.begin(), t.end(), number); it != std::sregex_iterator(); ++it)
                spans.emplace_back(it->position(), it->length());
            if (spans.empty()) return {t, "unchanged"};
            const auto [at, len] = spans[pick(spans.size())];
            const double v = std::strtod(t.substr(at, len).c_str(), nullptr);
            std::string by = pick(3) == 0 ? fmt::format("{:.17g}", v * (pick(2) ? 1.001 : 1000.0)) : kNumbers[pick(kNumbers.size())];
            const std::string was = t.substr(at, len);
            t.replace(at, len, by);
            return {t, fmt::format("number '{}' at byte {} -> '{}'", was, at, by)};
        }
        default: {  // a line dropped or repeated
            std::vector<std::string> lines;
            std::size_t b = 0;
            while (b < t.size()) {
                const std::size_t e = std::min(t.find('\n', b), t.size());
                lines.push_back(t.substr(b, e - b));
                b = e + 1;
            }
            if (lines.empty()) return {t, "unchanged"};
            const std::size_t k = pick(lines.size());
            const bool drop = pick(2) == 0;
            if (drop) lines.erase(lines.begin() + std::ptrdiff_t(k));
            else lines.insert(lines.begin() + std::ptrdiff_t(k), lines[k]);
            std::string out;
            for (const auto& l : lines) out += l + "\n";
            return {out, fmt::format("line {} {}", k + 1, drop ? "dropped" : "repeated")};
        }
    }
}

}  // namespace

TEST_CASE("fuzz: mutated points and zones files end in exit 0 or 2, never a crash, hang or exit 1", "[fuzz]") {
    test::ScratchDir dir("fuzz");
    test::SyntheticCase base(dir);
    const fs::path caseFile = base.write();
    {  // coarser than the other tests' (the grid and meshes are not what is tested): ~0.3 s a run
        std::string text = readText(caseFile);
        for (const auto& [from, to] : std::vector<std::pair<std::string, std::string>>{
                 {"cell_size = 2.0", "cell_size = 6.0"}, {"\nedge_length = 5.0", "\nedge_length = 15.0"},
                 {"far_edge_length = 10.0", "far_edge_length = 30.0"},
                 {"structure_edge_length = 1.0", "structure_edge_length = 2.5"}}) {
            const auto at = text.find(from);
            REQUIRE(at != std::string::npos);
            text.replace(at, from.size(), to);
        }
        std::ofstream(caseFile) << text;
    }
    const std::string points = readText(dir / "points.xyz"), zones = readText(dir / "zones.geojson");
    const int runs = std::stoi(env("SABO_FUZZ_RUNS", "110"));
    // The runs inherit it: pipeline then skips the re-exec that sets it (main.cpp), a third of
    // a run's start-up (loading its 189 shared libraries takes ~0.3 s a process).
    setenv("OMP_WAIT_POLICY", "passive", 1);
    std::mt19937_64 rng(20261221);
    const auto began = std::chrono::steady_clock::now();
    struct Job {
        pid_t pid;
        int index;
        std::string what;
        fs::path log;
        std::chrono::steady_clock::time_point began;
    };
    double seconds0 = 0, seconds2 = 0;
    int exit0 = 0, exit2 = 0, bad = 0;
    auto settle = [&](const Job& j) {
        const Run r = finish(j.pid, j.log, 60);
        const double took = std::chrono::duration<double>(std::chrono::steady_clock::now() - j.began).count();
        (r.exitCode == 0 ? seconds0 : seconds2) += took;
        if (r.exitCode == 0) ++exit0;
        else if (r.exitCode == 2) ++exit2;
        else {
            ++bad;
            UNSCOPED_INFO(fmt::format("run {} ({}): exit {}\n{}", j.index, j.what, r.exitCode, r.log));
        }
    };
    std::vector<Job> running;
    for (int k = 0; k < runs; ++k) {
        // Each run in its own folder with its own copy of the inputs.
        const fs::path d = dir / fmt::format("r{:03d}", k);
        fs::create_directories(d);
        const bool onPoints = k % 3 != 2;  // two thirds the points, a third the zones
        const Mutation m = mutate(onPoints ? points : zones, rng);
        std::ofstream(d / "points.xyz", std::ios::binary) << (onPoints ? m.text : points);
        std::ofstream(d / "zones.geojson", std::ios::binary) << (onPoints ? zones : m.text);
        fs::copy_file(caseFile, d / "case.toml", fs::copy_options::overwrite_existing);
        const std::string what = fmt::format("{}: {}", onPoints ? "points.xyz" : "zones.geojson", m.what);
        running.push_back({start({"build-terrain", "--case", (d / "case.toml").string(), "--out", (d / "out").string(),
                                  "--threads", "1"},
                                 d / "log"),
                           k, what, d / "log", std::chrono::steady_clock::now()});
        if (running.size() == 2) {  // two at a time (CI has two cores)
            for (const Job& j : running) settle(j);
            running.clear();
        }
    }
    for (const Job& j : running) settle(j);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - began).count();
    std::cout << fmt::format("fuzz: {} mutated inputs through build-terrain in {:.0f} s: {} exit 0 ({:.2f} s each), {} "
                             "exit 2 ({:.2f} s each), {} otherwise\n",
                             runs, seconds, exit0, seconds0 / std::max(exit0, 1), exit2, seconds2 / std::max(exit2, 1), bad);
    CHECK(bad == 0);
    CHECK(exit2 > runs / 4);  // the mutations do break the inputs
}
