// The case-file parameters of `pipeline build-terrain`: name, unit, default,
// valid range and meaning (README's case-file reference is generated from them).
#include "pipeline/build_terrain/BuildTerrain.hpp"

#include <limits>

namespace sabo {

std::vector<ParamSpec> buildTerrainParameters() {
    using T = ParamType;
    const double inf = std::numeric_limits<double>::infinity();
    return {
        {.key = "terrain.points", .type = T::Path, .required = true,
         .doc = "Elevation points: `x y z` text (spaces, commas or tabs; optional header), any OGR point "
                "layer (CSV with columns, GeoPackage, shapefile) or a GDAL raster (cell centres)."},
        {.key = "terrain.points_crs", .type = T::Crs, .defaultText = "the CRS stored in the points file",
         .doc = "CRS of the points, e.g. `EPSG:32652`; required when the file carries none, and must agree "
                "with it when it does."},
        {.key = "terrain.crs", .type = T::Crs,
         .defaultText = "the points' CRS; its UTM zone when geographic",
         .doc = "Projected (metric) CRS of every output. Points and zones are reprojected into it."},
        {.key = "terrain.nodata", .type = T::Number, .unit = "m", .defaultText = "none",
         .doc = "Elevation value that marks a missing point (e.g. -9999); such points are dropped, not interpolated."},
        {.key = "terrain.x_field", .type = T::String, .defaultText = "auto (x, easting, lon, longitude)",
         .doc = "Column holding x in a CSV/OGR points layer."},
        {.key = "terrain.y_field", .type = T::String, .defaultText = "auto (y, northing, lat, latitude)",
         .doc = "Column holding y in a CSV/OGR points layer."},
        {.key = "terrain.z_field", .type = T::String, .defaultText = "auto (z, elevation, height, elev)",
         .doc = "Column holding the elevation in a CSV/OGR points layer."},
        {.key = "terrain.zones", .type = T::Path, .required = true,
         .doc = "Zones, structures and monitors: any OGR vector file (see README, Zones)."},
        {.key = "terrain.cell_size", .type = T::Number, .unit = "m", .defaultValue = 1.0, .min = 0,
         .max = 1000, .minExclusive = true, .doc = "DEM cell size (cell-centre registration)."},
        {.key = "terrain.interpolation", .type = T::Choice, .defaultValue = std::string("natural_neighbour"),
         .choices = {"natural_neighbour", "linear", "sibson_c1"},
         .doc = "Surface through the points: natural-neighbour C0, linear TIN, or Sibson C1 clamped to "
                "the natural neighbours' range."},
        {.key = "terrain.bounds", .type = T::NumberList, .unit = "m",
         .defaultText = "the box of the points' convex hull", .listSize = 4,
         .doc = "DEM extent `[xmin, ymin, xmax, ymax]` in the terrain CRS; cells outside the hull are nodata."},
        {.key = "terrain.contour_interval", .type = T::Number, .unit = "m", .defaultValue = 10.0, .min = 0,
         .max = 10000, .minExclusive = true, .doc = "Contour interval of contours.gpkg and the preview."},
        {.key = "terrain.leave_out_fraction", .type = T::Number, .defaultValue = 0.05, .min = 0, .max = 0.5,
         .minExclusive = true, .doc = "Share of points withheld for the leave-out accuracy check."},
        {.key = "terrain.leave_out_seed", .type = T::Integer, .defaultValue = 1LL, .min = 0, .max = 4294967295.0,
         .doc = "Seed of the random leave-out selection (reproducible)."},
        {.key = "mesh.edge_length", .type = T::Number, .unit = "m", .defaultValue = 2.0, .min = 0, .max = 1000,
         .minExclusive = true, .doc = "Terrain triangle edge length along the flow path."},
        {.key = "mesh.far_edge_length", .type = T::Number, .unit = "m", .defaultValue = 6.0, .min = 0,
         .max = 10000, .doc = "Terrain edge length away from the flow path (0 = uniform `mesh.edge_length`)."},
        {.key = "mesh.flow_path_width", .type = T::Number, .unit = "m", .defaultValue = 60.0, .min = 0,
         .max = inf, .minExclusive = true,
         .doc = "Distance from the centreline within which `mesh.edge_length` applies; the size grows to "
                "`mesh.far_edge_length` over the same distance again."},
        {.key = "mesh.structure_edge_length", .type = T::Number, .unit = "m", .defaultValue = 1.0, .min = 0,
         .max = 1000, .minExclusive = true, .doc = "Triangle edge length on check dam and building solids."},
    };
}

}  // namespace sabo
