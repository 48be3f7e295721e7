#pragma once
// [[basal]]: the fluid's basal resistance law per wall part (docs/physics.md 5b,
// solver/walls/BasalLaw.hpp), declared once in BasalParameters.cpp.
#include "pipeline/case/ParamGroup.hpp"
#include "pipeline/rigid/RigidParts.hpp"
#include "solver/core/BasalLawParams.hpp"

#include <string>
#include <vector>

namespace sabo {

struct BasalSpec {
    std::vector<std::string> parts;  // wall parts or rigid names; empty: every part no other entry names
    solver::BasalLaw law;
};

const ParamGroup<BasalSpec>& basalParameters();

// The law of every wall part of `rigids` (in the solver's part order: rigid by rigid, each
// surface's parts in order) from [[basal]]: free slip where no entry applies. Throws
// InputError naming basal[k].parts for a name that is no part, or a part two entries name.
std::vector<solver::BasalLaw> basalLawsByPart(const CaseFile& cf, const std::vector<BasalSpec>& specs,
                                              const std::vector<RigidPart>& rigids);

}  // namespace sabo
