include(SaboModule)
# Surface meshes with gmsh: the terrain shell, structure solids, clipping to the terrain,
# the plain SurfaceMesh and MSH 4.1 in and out.
sabo_module(NAME mesh DEPS sabo::core sabo::terrain Gmsh::Gmsh OpenMP::OpenMP_CXX spdlog::spdlog fmt::fmt)
