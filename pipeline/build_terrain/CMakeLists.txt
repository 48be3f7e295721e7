include(SaboModule)
# `pipeline build-terrain`: elevation points and zones to the DEM, its rasters, contours,
# zones, the terrain and structure meshes and the preview (BuildTerrain, Preview); for a
# generic case the rigid parts as mesh/rigid.msh (BuildRigidMeshes).
sabo_module(NAME build_terrain DEPS sabo::case sabo::draw sabo::rigid sabo::core sabo::terrain sabo::mesh
            PkgConfig::CAIRO nlohmann_json::nlohmann_json spdlog::spdlog fmt::fmt)
