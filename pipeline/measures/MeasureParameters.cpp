#include "pipeline/measures/MeasureParameters.hpp"

namespace sabo {

const ParamGroup<MeasureSettings>& measureParameters() {
    static const auto g = declare<MeasureSettings>("analyse", [](ParamGroup<MeasureSettings>& g) {
        g.number("monitor_radius", &MeasureSettings::monitorRadius,
                 {.unit = "m", .min = 0, .max = 1000, .minExclusive = true,
                  .doc = "Plan radius around a monitor over which the bed (grain tops) and flow surfaces are taken."});
    });
    return g;
}

MeasureSettings readMeasureSettings(const CaseFile& cf) { return measureParameters().from(cf); }

}  // namespace sabo
