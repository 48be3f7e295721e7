include(SaboModule)
sabo_module(NAME mesh DEPS sabo::terrain Gmsh::Gmsh spdlog::spdlog fmt::fmt)
