#pragma once
// The whole case-file schema: the case-level keys plus every stage's own.
#include "pipeline/case/CaseFile.hpp"

#include <vector>

namespace sabo {

std::vector<ParamSpec> caseParameters();

}  // namespace sabo
