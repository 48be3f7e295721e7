// Case-file parameters of terrain cases in `pipeline simulate` ([seeding], [[scenario]]),
// with unit, default, range and meaning like every other key (README's reference).
#include "pipeline/simulate/TerrainSimulate.hpp"

#include "pipeline/simulate/TerrainCase.hpp"

#include <limits>

namespace sabo {

std::vector<ParamSpec> terrainSimulateParameters() {
    using T = ParamType;
    const double inf = std::numeric_limits<double>::infinity();
    const TerrainCaseOptions o;
    return {
        // [seeding]: how a terrain case fills its zones.
        {.key = "seeding.particle_spacing", .type = T::Number, .unit = "m", .defaultValue = o.particleSpacing,
         .min = 0, .max = inf, .minExclusive = true,
         .doc = "Terrain cases: L0 of the SPH slurry seeded in the source zone (0.8 m gives the study's ~11,300 "
                "particles for 5,800 m3); also the solver's particle spacing."},
        {.key = "seeding.source_fill", .type = T::Choice, .defaultValue = std::string("level"),
         .choices = {"level", "layer"},
         .doc = "level: the source polygon filled up to a horizontal level (ponded water); layer: a uniform "
                "layer of volume / area over the ground."},
        {.key = "seeding.hydrostatic", .type = T::Boolean, .defaultValue = true,
         .doc = "Start each slurry column in hydrostatic balance below its top instead of at rho0."},
        {.key = "seeding.grain_spacing", .type = T::Number, .unit = "m", .defaultValue = o.grainSpacing, .min = 0,
         .max = inf, .minExclusive = true,
         .doc = "Lattice spacing of the DEM grain columns in the sediment zones (the study: 1-2 m)."},
        {.key = "seeding.grain_radius_spread", .type = T::Number, .defaultValue = o.grainRadiusSpread, .min = 0,
         .max = 0.499, .doc = "Relative half-width of the uniform grain-radius distribution."},
        {.key = "seeding.grain_material", .type = T::String, .defaultText = "the first [[grain_material]]",
         .doc = "Grain material of the sediment zones' DEM grains. Without any [[grain_material]] the grains are "
                "seeded and written to grains.h5 for inspection only."},
        {.key = "seeding.seed", .type = T::Integer, .defaultValue = static_cast<long long>(o.seed), .min = 0,
         .max = 1e18, .doc = "Random seed of the grain radii (same seed, same grains)."},

        // [[scenario]]: named variants, run with `pipeline simulate --scenario NAME`.
        {.key = "scenario[].name", .type = T::String, .required = true,
         .doc = "Scenario name for --scenario; its run goes to DIR/simulate-NAME."},
        {.key = "scenario[].description", .type = T::String, .defaultValue = std::string(),
         .doc = "Free text describing the scenario."},
        {.key = "scenario[].remove_structures", .type = T::StringList, .defaultText = "[]",
         .doc = "Structures (zone names, e.g. \"check_dam\") left out of the walls (terrain cases only)."},
        {.key = "scenario[].set", .type = T::StringList, .defaultText = "[]",
         .doc = "Overrides \"key=value\" applied to the case for this scenario (before any --set)."},
    };
}

}  // namespace sabo
