// Case-file parameters of terrain cases in `pipeline simulate` ([seeding], [[scenario]]),
// with member, unit, default, range and meaning like every other key (docs/case-file.md).
#include "pipeline/simulate/TerrainSimulate.hpp"

#include <limits>

namespace sabo {

const ParamGroup<SeedingOptions>& seedingParameters() {
    static const auto g = declare<SeedingOptions>("seeding", [](ParamGroup<SeedingOptions>& g) {
        using S = SeedingOptions;
        using O = TerrainCaseOptions;
        const double inf = std::numeric_limits<double>::infinity();
        Names<seeding::FillRule> rules;
        for (const char* n : {"level", "layer"}) rules.emplace_back(n, seeding::fillRuleFromString(n, ""));
        g.choice("source_fill", in(&S::zones, &O::sourceFill), rules,
                 {.doc = "level: the source polygon filled up to a horizontal level (ponded water); layer: a uniform "
                         "layer of volume / area over the ground."});
        g.boolean("hydrostatic", &S::hydrostatic,
                  {.doc = "Start each slurry column in hydrostatic balance below its top instead of at rho0."});
        g.number("grain_spacing", in(&S::zones, &O::grainSpacing),
                 {.unit = "m", .min = 0, .max = inf, .minExclusive = true,
                  .doc = "Lattice spacing of the DEM grain columns in the sediment zones (the study: 1-2 m)."});
        g.number("grain_radius_spread", in(&S::zones, &O::grainRadiusSpread),
                 {.min = 0, .max = 0.499, .doc = "Relative half-width of the uniform grain-radius distribution."});
        g.text("grain_material", &S::grainMaterial,
               {.defaultText = "the first [[grain_material]]",
                .doc = "Grain material of the sediment zones' DEM grains. Without any [[grain_material]] the grains "
                       "are seeded and written to grains.h5 for inspection only."});
        g.integer("seed", in(&S::zones, &O::seed),
                  {.min = 0, .max = 1e18, .doc = "Random seed of the grain radii (same seed, same grains)."});
    });
    return g;
}

// Named variants, run with `pipeline simulate --scenario NAME`.
const ParamGroup<ScenarioSpec>& scenarioParameters() {
    static const auto g = declare<ScenarioSpec>("scenario[]", [](ParamGroup<ScenarioSpec>& g) {
        using S = ScenarioSpec;
        g.text("name", &S::name,
               {.required = true, .doc = "Scenario name for --scenario; its run goes to DIR/simulate-NAME."});
        g.text("description", &S::description, {.doc = "Free text describing the scenario."});
        g.strings("remove_structures", &S::removeStructures,
                  {.doc = "Structures (zone names, e.g. \"check_dam\") left out of the walls (terrain cases only)."});
        g.strings("set", &S::set,
                  {.doc = "Overrides \"key=value\" applied to the case for this scenario (before any --set)."});
    });
    return g;
}

}  // namespace sabo
