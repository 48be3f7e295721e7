include(SaboModule)
# `pipeline simulate`: the case read and checked (SimulateSetup, SimulateGrains; a terrain
# case from build-terrain's outputs: TerrainSimulate, TerrainCase, seeding/), the coupled
# SPH-DEM run with its snapshots, probes (FlowProbes), hazard maxima (HazardMaxima),
# checkpoints and the stop at rest (RestDetector).
sabo_module(NAME simulate DEPS sabo::case sabo::measures sabo::rigid sabo::core sabo::terrain sabo::mesh sabo::solver
            nlohmann_json::nlohmann_json spdlog::spdlog fmt::fmt OpenMP::OpenMP_CXX)
