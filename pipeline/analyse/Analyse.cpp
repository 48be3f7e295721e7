// `pipeline analyse`. Steps:
//   1. read the settings and field observations from the case file (AnalyseParameters);
//   2. read build-terrain's DEM, hillshade and zones from DIR/terrain;
//   3. analyse the chosen run (DIR/simulate or DIR/simulate-NAME), and every other
//      finished scenario in DIR for the comparison (RunAnalysis);
//   4. write rasters, tables, figures, report.md and summary.json into
//      DIR/analyse.partial and rename it to DIR/analyse.
#include "pipeline/analyse/Analyse.hpp"

#include "pipeline/case/OutputDir.hpp"
#include "pipeline/analyse/AnalyseOutputs.hpp"
#include "pipeline/analyse/RunAnalysis.hpp"
#include "core/Error.hpp"
#include "terrain/Raster.hpp"

#include <fmt/format.h>
#include <spdlog/spdlog.h>

namespace sabo {

namespace fs = std::filesystem;
using namespace analysis;

namespace {

fs::path requireTerrainFile(const fs::path& p, const CaseFile& cf, const fs::path& out) {
    if (!fs::is_regular_file(p))
        throw InputError(fmt::format("{}: not found; run `pipeline build-terrain --case {} --out {}` first",
                                     p.string(), cf.file().string(), out.string()));
    return p;
}

AnalysisSettings readSettings(const CaseFile& cf, const ZoneSet& zones) {
    AnalysisSettings s;
    s.restSpeed = cf.number("analyse.rest_speed");
    s.zones = cf.strings("analyse.zones");
    if (!cf.has("analyse.zones"))
        for (const Zone* z : zones.withRole(ZoneRole::Analysis)) s.zones.push_back(z->name);
    s.dam = cf.string("analyse.dam");
    if (!cf.has("analyse.dam") && !zones.find(s.dam)) s.dam.clear();  // the default names a dam the case may not have
    s.damReach = cf.number("analyse.dam_reach");
    s.monitorRadius = cf.number("analyse.monitor_radius");
    s.stableTolerance = cf.number("analyse.stable_tolerance");
    s.hazardMinDepth = cf.number("analyse.hazard_min_depth");
    s.takahashi.fluidDensity = cf.number("analyse.takahashi.fluid_density");
    s.takahashi.grainDensity = cf.number("analyse.takahashi.grain_density");
    s.takahashi.frictionAngleDeg = cf.number("analyse.takahashi.friction_angle");
    s.takahashi.packedConcentration = cf.number("analyse.takahashi.packed_concentration");
    try {
        validate(s.takahashi);
    } catch (const std::invalid_argument& e) {
        throw InputError(fmt::format("{}: [analyse.takahashi]: {}", cf.file().string(), e.what()));
    }
    // Bulk volume of grains: the sediment zones' porosity, weighted by their solid volume.
    double solid = 0, weighted = 0;
    for (const Zone* z : zones.withRole(ZoneRole::Sediment)) {
        const double v = z->number("solid_volume_m3");
        solid += v;
        weighted += v * z->number("porosity");
    }
    if (solid > 0) s.bedPorosity = weighted / solid;
    return s;
}

Observations readObservations(const CaseFile& cf) {
    Observations o;
    o.released = cf.optionalNumber("analyse.field.released_volume_m3");
    o.entrained = cf.optionalNumber("analyse.field.entrained_solid_volume_m3");
    const auto names = cf.strings("analyse.field.deposit_zones");
    const auto volumes = cf.has("analyse.field.deposit_volumes_m3") ? cf.numbers("analyse.field.deposit_volumes_m3")
                                                                      : std::vector<double>{};
    if (names.size() != volumes.size())
        throw InputError(fmt::format("{}: analyse.field.deposit_zones has {} names but deposit_volumes_m3 {} "
                                     "values; expected one volume per zone",
                                     cf.file().string(), names.size(), volumes.size()));
    for (std::size_t k = 0; k < names.size(); ++k) o.deposits.push_back({names[k], volumes[k]});
    o.reached = cf.strings("analyse.field.structures_reached");
    o.notReached = cf.strings("analyse.field.structures_not_reached");
    if (cf.has("analyse.field.max_erosion_depth_m")) {
        const auto r = cf.numbers("analyse.field.max_erosion_depth_m");
        o.maxErosion = std::pair{r[0], r[1]};
    }
    return o;
}

}  // namespace

void analyse(const CaseFile& cf, const AnalyseOptions& o) {
    cf.requireTable("terrain", "`pipeline analyse` reads a terrain case's build-terrain and simulate outputs");
    // 2. Terrain.
    const fs::path terrainDir = o.outDir / "terrain";
    TerrainInputs t;
    t.data.dem = readRaster(requireTerrainFile(terrainDir / "dem.tif", cf, o.outDir));
    t.hillshade = readRaster(requireTerrainFile(terrainDir / "hillshade.tif", cf, o.outDir));
    t.data.zones = readZones(requireTerrainFile(terrainDir / "zones.gpkg", cf, o.outDir), t.data.dem.crs());
    validateZones(t.data.zones, t.data.dem);
    // 1. Settings.
    const AnalysisSettings settings = readSettings(cf, t.data.zones);
    const Observations obs = readObservations(cf);
    for (const auto& [key, names] : {std::pair{"analyse.field.structures_reached", &obs.reached},
                                     {"analyse.field.structures_not_reached", &obs.notReached}})
        for (const auto& n : *names)
            if (const Zone* z = t.data.zones.find(n); !z || z->role != ZoneRole::Structure)
                throw InputError(fmt::format("{} = '{}': no structure of that name in {}", cf.where(key), n,
                                             t.data.zones.source));
    spdlog::info("analyse: {} over {} ({} zones: {})", o.scenario.empty() ? "base run" : "scenario " + o.scenario,
                 o.outDir.string(), settings.zones.size(), fmt::join(settings.zones, ", "));

    // 3. The chosen run first, then the other finished scenarios.
    std::vector<RunAnalysis> runs;
    auto analyseOne = [&](const std::string& scenario) {
        const SimulateRun run = openSimulateRun(o.outDir, scenario, cf.file().string());
        spdlog::info("  {}: {} snapshots to t = {} s{}", run.dir.string(), run.particleSnapshots.size(),
                     run.summary.value("end_time_s", 0.0), run.grainsSimulated() ? ", grains simulated" : "");
        runs.push_back(analyseRun(t.data, run, settings, obs.deposits, obs.entrained));
    };
    analyseOne(o.scenario);
    for (const auto& name : finishedScenarios(o.outDir))
        if (name != o.scenario) analyseOne(name);

    // 4. Outputs.
    const std::string stage = o.scenario.empty() ? "analyse" : "analyse-" + o.scenario;
    StagedOutput staged(o.outDir, {stage});
    writeAnalysis(staged.partial(stage), t, settings, obs, runs,
                  {cf.file().string(), cf.string("case.name"), o.outDir, stage});
    staged.commit();
    spdlog::info("analyse: report in {}", (o.outDir / stage / "report.md").string());
}

}  // namespace sabo
