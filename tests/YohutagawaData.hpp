#pragma once
// The shipped Yohutagawa inputs, interpolated the way build-terrain does, for tests
// that need the real DEM and zones without running the pipeline.
#include "TestSupport.hpp"
#include "terrain/Interpolate.hpp"
#include "terrain/PointCloud.hpp"
#include "terrain/Zones.hpp"

namespace sabo::test {

inline std::filesystem::path yohutagawaDir() { return sourceDir() / "data/yohutagawa"; }

// Natural-neighbour DEM of data/yohutagawa/points.xyz (EPSG:32652) at `cell` metres.
inline Heightfield yohutagawaDem(double cell) {
    PointReadOptions opts;
    opts.crs = "EPSG:32652";
    PointCloud cloud = readPoints(yohutagawaDir() / "points.xyz", opts);
    cleanPoints(cloud, std::nullopt, "points.xyz");
    const SurfaceInterpolator surface(cloud);
    return surface.grid(GridSpec::covering(surface.hullBox(), cell), InterpolationMethod::NaturalNeighbour);
}

// data/yohutagawa/zones.geojson in the DEM's CRS, bed slopes computed on `dem`.
inline ZoneSet yohutagawaZones(const Heightfield& dem) {
    ZoneSet zones = readZones(yohutagawaDir() / "zones.geojson", dem.crs());
    computeBedSlopes(zones, dem);
    return zones;
}

}  // namespace sabo::test
