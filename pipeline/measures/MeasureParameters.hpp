#pragma once
// Keys of the measurements that the simulate stage's probes and the analyse stage both
// make, so that probes.csv and the report measure alike: the plan radius of the bed and
// flow surfaces at a monitor.
#include "pipeline/case/ParamGroup.hpp"

namespace sabo {

struct MeasureSettings {
    double monitorRadius = 3;  // m
};

const ParamGroup<MeasureSettings>& measureParameters();
MeasureSettings readMeasureSettings(const CaseFile& cf);

}  // namespace sabo
