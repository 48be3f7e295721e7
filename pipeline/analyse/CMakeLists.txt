include(SaboModule)
# `pipeline analyse`: a terrain case's build-terrain and simulate outputs (SimulateRun) to
# deposits, zone volumes, mass balance, monitor and front histories, wall forces, hazard
# maps and the Takahashi comparison (RunAnalysis), written as rasters, tables, figures,
# report.md and summary.json (AnalyseOutputs, Figures, Report).
sabo_module(NAME analyse DEPS sabo::case sabo::measures sabo::draw sabo::core sabo::terrain sabo::solver
            nlohmann_json::nlohmann_json spdlog::spdlog fmt::fmt)
