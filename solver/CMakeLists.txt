include(SaboModule)
sabo_module(NAME solver DEPS sabo::core Eigen3::Eigen hdf5::hdf5 OpenMP::OpenMP_CXX spdlog::spdlog fmt::fmt)
