#include "pipeline/case/CaseInfo.hpp"

namespace sabo {

const ParamGroup<CaseInfo>& caseInfoParameters() {
    static const auto g = declare<CaseInfo>("case", [](ParamGroup<CaseInfo>& g) {
        g.text("name", &CaseInfo::name,
               {.defaultText = "the case file's folder name", .doc = "Name of the case, used in reports and figure titles."});
        g.text("description", &CaseInfo::description, {.doc = "Free text describing the case."});
    });
    return g;
}

CaseInfo readCaseInfo(const CaseFile& cf) { return caseInfoParameters().from(cf); }

}  // namespace sabo
