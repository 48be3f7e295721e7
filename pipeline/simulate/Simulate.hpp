#pragma once
// Stage 2, `pipeline simulate`: a case file's fluid blocks, materials and rigid walls →
// SPH run → DIR/simulate/ with particle snapshots (HDF5 + particles.xdmf for ParaView),
// probes.csv, the last checkpoint and summary.json. The case is checked completely
// before the run (SimulateSetup); outputs are staged in DIR/simulate.partial/ and renamed
// at the end. Ctrl-C (SIGINT/SIGTERM) writes a checkpoint, keeps the partial folder and
// returns kInterrupted; `--resume` continues from that checkpoint bit-identically.
// A terrain case (with [terrain]) takes its fluid and walls from build-terrain's outputs
// in the same DIR instead (TerrainSimulate.hpp).
#include "pipeline/case/CaseFile.hpp"

#include <filesystem>
#include <optional>
#include <vector>

namespace sabo {

std::vector<ParamSpec> simulateParameters();

struct SimulateOptions {
    std::filesystem::path outDir;
    bool resume = false;
    int threads = 0;               // > 0 overrides simulate.threads
    std::optional<double> stopAt;  // s: behave as if interrupted at the first step past it
    std::string commandLine;       // how this run was started, for the resume hint
    std::string scenario;          // [[scenario]] name ("" = base case); output DIR/simulate-NAME
};

constexpr int kInterrupted = 130;  // exit code of an interrupted run (checkpoint written), as after SIGINT

// Returns 0 when the run reached end_time, kInterrupted when it stopped early.
int simulate(const CaseFile& config, const SimulateOptions& options);

}  // namespace sabo
