include(SaboModule)
# GIS in and out, no physics: point clouds, rasters and the DEM, zones, CRS, contours
# (GDAL behind terrain/gdal/).
sabo_module(NAME terrain DEPS sabo::core GDAL::GDAL spdlog::spdlog fmt::fmt OpenMP::OpenMP_CXX)
# CGAL stays inside terrain (Interpolate.cpp); exact predicates need GMP/MPFR.
target_link_libraries(sabo_terrain PRIVATE CGAL::CGAL)
