#pragma once
// The case-file parameters of `pipeline analyse` (AnalyseParameters.cpp declares them) and
// what they fill. The zones give some of their defaults (the analysis zones, the dam) and
// what the observations may name, so both reads take them.
#include "pipeline/case/ParamGroup.hpp"
#include "pipeline/analyse/AnalyseOutputs.hpp"
#include "pipeline/analyse/RunAnalysis.hpp"
#include "terrain/Zones.hpp"

#include <array>
#include <optional>
#include <string>
#include <vector>

namespace sabo {

// [analyse.field] as the case gives it (readObservations turns it into analysis::Observations).
struct FieldObservations {
    std::optional<double> released, entrained;  // m3
    std::vector<std::string> depositZones;
    std::vector<double> depositVolumes;         // m3, one per zone
    std::vector<std::string> reached, notReached;
    std::optional<std::array<double, 2>> maxErosion;  // m, [low, high]
};

const ParamGroup<analysis::AnalysisSettings, ZoneSet>& analysisParameters();
const ParamGroup<FieldObservations, ZoneSet>& fieldParameters();

// Settings and observations; throws InputError naming the key for values the zones contradict.
analysis::AnalysisSettings readAnalysisSettings(const CaseFile& cf, const ZoneSet& zones);
analysis::Observations readObservations(const CaseFile& cf, const ZoneSet& zones);

}  // namespace sabo
