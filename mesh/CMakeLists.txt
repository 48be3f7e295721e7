include(SaboModule)
sabo_module(NAME mesh DEPS sabo::core sabo::terrain Gmsh::Gmsh OpenMP::OpenMP_CXX spdlog::spdlog fmt::fmt)
