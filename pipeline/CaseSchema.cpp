#include "pipeline/CaseSchema.hpp"

#include "pipeline/Analyse.hpp"
#include "pipeline/BuildTerrain.hpp"
#include "pipeline/CaseInfo.hpp"
#include "pipeline/Simulate.hpp"

namespace sabo {

std::vector<ParamSpec> caseParameters() {
    std::vector<ParamSpec> all = caseInfoParameters().specs();
    for (auto& p : buildTerrainParameters()) all.push_back(p);
    for (auto& p : simulateParameters()) all.push_back(p);
    for (auto& p : analyseParameters()) all.push_back(p);
    return all;
}

}  // namespace sabo
