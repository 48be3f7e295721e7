#pragma once
// Stage 1, `pipeline build-terrain`: raw elevation points and GIS zones →
// georeferenced DEM and derived rasters (DIR/terrain/) and rigid shell meshes
// of the terrain, check dam and buildings (DIR/mesh/). Steps are numbered as in
// README.md; each logs a progress line with its timing.
#include "pipeline/case/CaseFile.hpp"

#include <filesystem>
#include <vector>

namespace sabo {

// The case-file parameters this stage reads (declared here, where they are used).
std::vector<ParamSpec> buildTerrainParameters();

struct BuildTerrainOptions {
    std::filesystem::path outDir;
};

// Runs the stage. On any error nothing is left in outDir that looks complete:
// outputs are written under outDir/*.partial and renamed at the end.
void buildTerrain(const CaseFile& config, const BuildTerrainOptions& options);

}  // namespace sabo
