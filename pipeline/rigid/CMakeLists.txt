include(SaboModule)
# The [[rigid]] parts of a generic case as solver triangle surfaces (open tanks, boxes,
# cylinders, drums, mesh groups): build-terrain writes them as mesh/rigid.msh, simulate
# runs them as walls. Reads [[rigid]], simulate.dimension and simulate.particle_spacing.
sabo_module(NAME rigid DEPS sabo::case sabo::core sabo::mesh sabo::solver fmt::fmt)
