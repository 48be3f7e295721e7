#pragma once
// The [case] table every stage shares: the case's name and description.
#include "pipeline/case/ParamGroup.hpp"

#include <string>

namespace sabo {

struct CaseInfo {
    std::string name;         // "" when unset (the output folder then takes the case folder's name)
    std::string description;
};

const ParamGroup<CaseInfo>& caseInfoParameters();
CaseInfo readCaseInfo(const CaseFile& cf);

}  // namespace sabo
