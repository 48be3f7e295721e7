// The case-file parameters of `pipeline analyse` (README's case-file reference is
// generated from them). Field observations are optional: without them the report
// simply has no field column.
#include "pipeline/analyse/Analyse.hpp"

#include <limits>

namespace sabo {

std::vector<ParamSpec> analyseParameters() {
    using T = ParamType;
    const double inf = std::numeric_limits<double>::infinity();
    return {
        {.key = "analyse.rest_speed", .type = T::Number, .unit = "m/s", .defaultValue = 0.1, .min = 0, .max = inf,
         .minExclusive = true,
         .doc = "Material slower than this at the last snapshot counts as deposited; faster as still moving."},
        {.key = "analyse.zones", .type = T::StringList, .defaultText = "every zone with role analysis",
         .doc = "Polygon zones the deposit is integrated over (and the Takahashi inversion runs on)."},
        {.key = "analyse.dam", .type = T::String, .defaultValue = std::string("check_dam"),
         .doc = "Structure whose place along the thalweg marks \"at the dam\" for the flow head; \"\" for none."},
        {.key = "analyse.dam_reach", .type = T::Number, .unit = "m", .defaultValue = 20.0, .min = 0, .max = inf,
         .doc = "The front's peak velocity is \"at the dam\" when it happens within this chainage of the dam."},
        {.key = "analyse.monitor_radius", .type = T::Number, .unit = "m", .defaultValue = 3.0, .min = 0, .max = 1000,
         .minExclusive = true,
         .doc = "Plan radius around a monitor over which the bed (grain tops) and flow surfaces are taken."},
        {.key = "analyse.stable_tolerance", .type = T::Number, .unit = "m", .defaultValue = 0.05, .min = 0,
         .max = inf, .minExclusive = true,
         .doc = "Erosion depth has stabilised once it stays within this of its final value."},
        {.key = "analyse.hazard_min_depth", .type = T::Number, .unit = "m", .defaultValue = 0.1, .min = 0,
         .max = inf, .doc = "Cells with less flow depth do not set the speed and pressure maxima (splashes)."},
        {.key = "analyse.takahashi.fluid_density", .type = T::Number, .unit = "kg/m3", .defaultValue = 1000.0,
         .min = 0, .max = inf, .minExclusive = true, .doc = "rho_w of the Takahashi concentration (PHYSICS.md 8)."},
        {.key = "analyse.takahashi.grain_density", .type = T::Number, .unit = "kg/m3", .defaultValue = 2650.0,
         .min = 0, .max = inf, .minExclusive = true,
         .doc = "sigma, density of the bed grains (must exceed rho_w)."},
        {.key = "analyse.takahashi.friction_angle", .type = T::Number, .unit = "degree", .defaultValue = 31.0,
         .min = 0, .max = 90, .minExclusive = true, .doc = "phi, internal friction angle of the bed."},
        {.key = "analyse.takahashi.packed_concentration", .type = T::Number, .defaultValue = 0.6, .min = 0,
         .max = 1, .minExclusive = true, .doc = "C*, solid fraction of the settled bed; C is capped at 0.9 C*."},
        {.key = "analyse.field.released_volume_m3", .type = T::Number, .unit = "m3", .defaultText = "none",
         .min = 0, .max = inf, .doc = "Observed volume released in the source zone (for comparison only)."},
        {.key = "analyse.field.entrained_solid_volume_m3", .type = T::Number, .unit = "m3", .defaultText = "none",
         .min = 0, .max = inf, .doc = "Observed solid volume entrained from the channel."},
        {.key = "analyse.field.deposit_zones", .type = T::StringList, .defaultText = "[]",
         .doc = "Zones with an observed deposit volume, matched one to one with deposit_volumes_m3."},
        {.key = "analyse.field.deposit_volumes_m3", .type = T::NumberList, .unit = "m3", .defaultText = "[]", .min = 0,
         .doc = "Observed deposit volume in each of deposit_zones."},
        {.key = "analyse.field.structures_reached", .type = T::StringList, .defaultText = "[]",
         .doc = "Structures the observed flow reached (e.g. damaged buildings): the report checks that the "
                "simulated flow loaded them."},
        {.key = "analyse.field.structures_not_reached", .type = T::StringList, .defaultText = "[]",
         .doc = "Structures the observed flow did not reach: the report checks that no force acted on them."},
        {.key = "analyse.field.max_erosion_depth_m", .type = T::NumberList, .unit = "m", .defaultText = "none", .min = 0,
         .listSize = 2, .doc = "Observed range [low, high] of the maximum erosion depth around the monitors."},
    };
}

}  // namespace sabo
