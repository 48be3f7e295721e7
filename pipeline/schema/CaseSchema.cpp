#include "pipeline/schema/CaseSchema.hpp"

#include "pipeline/analyse/Analyse.hpp"
#include "pipeline/build_terrain/BuildTerrain.hpp"
#include "pipeline/simulate/Simulate.hpp"

namespace sabo {

std::vector<ParamSpec> caseParameters() {
    std::vector<ParamSpec> all = {
        {.key = "case.name", .type = ParamType::String, .defaultText = "the case file's folder name",
         .doc = "Name of the case, used in reports and figure titles."},
        {.key = "case.description", .type = ParamType::String, .defaultValue = std::string(),
         .doc = "Free text describing the case."},
    };
    for (auto& p : buildTerrainParameters()) all.push_back(p);
    for (auto& p : simulateParameters()) all.push_back(p);
    for (auto& p : analyseParameters()) all.push_back(p);
    return all;
}

}  // namespace sabo
