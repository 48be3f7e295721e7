#include "pipeline/schema/CaseSchema.hpp"

#include "pipeline/analyse/Analyse.hpp"
#include "pipeline/build_terrain/BuildTerrain.hpp"
#include "pipeline/case/CaseInfo.hpp"
#include "pipeline/simulate/Simulate.hpp"

namespace sabo {

std::vector<ParamSpec> caseParameters() {
    std::vector<ParamSpec> all = caseInfoParameters().specs();
    for (auto& p : buildTerrainParameters()) all.push_back(p);
    for (auto& p : simulateParameters()) all.push_back(p);
    for (auto& p : analyseParameters()) all.push_back(p);
    return all;
}

}  // namespace sabo
