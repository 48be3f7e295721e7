#pragma once
// Stage 3, `pipeline analyse`: build-terrain's DEM and zones + simulate's snapshots and
// probes → DIR/analyse/ (DIR/analyse-NAME for --scenario NAME): deposit and hazard
// rasters (GeoTIFF on the DEM grid), zone volumes, mass balance, erosion at the
// monitors, the Takahashi inversion, the flow head, impact forces, a comparison of every
// finished scenario in DIR, figures (gnuplot; the deposit map with cairo), report.md and
// summary.json (docs/yohutagawa.md, "What the analysis stage reports"; issue 6).
// Outputs are staged in DIR/analyse.partial/ and renamed at the end.
#include "pipeline/case/CaseFile.hpp"

#include <filesystem>
#include <string>
#include <vector>

namespace sabo {

std::vector<ParamSpec> analyseParameters();

struct AnalyseOptions {
    std::filesystem::path outDir;  // the --out of build-terrain and simulate
    std::string scenario;          // "" = the base run DIR/simulate
};

// Throws InputError (file, what, expected) for missing or inconsistent inputs.
void analyse(const CaseFile& config, const AnalyseOptions& options);

}  // namespace sabo
