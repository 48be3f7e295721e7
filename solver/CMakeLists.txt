include(SaboModule)
# Particles and physics, no GIS: SPH, DEM, their coupling, rigid walls, outflow, HDF5/XDMF
# snapshots and checkpoints.
sabo_module(NAME solver DEPS sabo::core Eigen3::Eigen hdf5::hdf5 OpenMP::OpenMP_CXX spdlog::spdlog fmt::fmt)
