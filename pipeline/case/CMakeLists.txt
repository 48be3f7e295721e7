include(SaboModule)
# What every stage shares: the case file (TOML validated against the declared parameters,
# CaseFile), the staged output folders (DIR/<stage>.partial renamed when the stage
# succeeds, OutputDir) and step timing (Stopwatch). terrain: the CRS type of Crs keys.
sabo_module(NAME case DEPS sabo::core sabo::terrain tomlplusplus::tomlplusplus fmt::fmt)
