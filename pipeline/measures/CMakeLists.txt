include(SaboModule)
# What simulate's flow probes and analyse both measure, defined once: chainage along the
# thalweg, the flow front, erosion and flow depth at a monitor, the deposit on the DEM's
# cells; and the names of the files and probes.csv columns simulate writes for analyse
# (RunFiles.hpp). Namespace sabo::analysis, as before the split.
sabo_module(NAME measures DEPS sabo::case sabo::terrain)
