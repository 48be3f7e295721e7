// Temporary while the terrain modules land (replaced in the next commit).
#include "pipeline/BuildTerrain.hpp"

#include <stdexcept>

namespace sabo {
void buildTerrain(const CaseFile&, const BuildTerrainOptions&) { throw std::runtime_error("build-terrain: not built yet"); }
}  // namespace sabo
