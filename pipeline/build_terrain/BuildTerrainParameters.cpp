// The case-file parameters of `pipeline build-terrain`: name, member, unit, default,
// valid range and meaning (docs/case-file.md is generated from them).
#include "pipeline/build_terrain/BuildTerrain.hpp"

#include "terrain/Crs.hpp"

#include <limits>

namespace sabo {

const ParamGroup<TerrainSettings>& terrainParameters() {
    static const auto g = declare<TerrainSettings>("terrain", [](ParamGroup<TerrainSettings>& g) {
        using S = TerrainSettings;
        g.path("points", &S::points,
               {.required = true,
                .doc = "Elevation points: `x y z` text (spaces, commas or tabs; optional header), any OGR point "
                       "layer (CSV with columns, GeoPackage, shapefile) or a GDAL raster (cell centres)."});
        g.crs("points_crs", &S::pointsCrs,
              {.defaultText = "the CRS stored in the points file",
               .doc = "CRS of the points, e.g. `EPSG:32652`; required when the file carries none, and must agree "
                      "with it when it does."});
        const Key crs = g.crs("crs", &S::crs,
                              {.defaultText = "the points' CRS; its UTM zone when geographic",
                               .doc = "Projected (metric) CRS of every output. Points and zones are reprojected into it."});
        g.number("nodata", &S::nodata,
                 {.unit = "m",
                  .doc = "Elevation value that marks a missing point (e.g. -9999); such points are dropped, not "
                         "interpolated."});
        g.text("x_field", &S::xField,
               {.defaultText = "auto (x, easting, lon, longitude)", .doc = "Column holding x in a CSV/OGR points layer."});
        g.text("y_field", &S::yField,
               {.defaultText = "auto (y, northing, lat, latitude)", .doc = "Column holding y in a CSV/OGR points layer."});
        g.text("z_field", &S::zField,
               {.defaultText = "auto (z, elevation, height, elev)",
                .doc = "Column holding the elevation in a CSV/OGR points layer."});
        g.path("zones", &S::zones,
               {.defaultText = "none: a terrain-only run (DEM, rasters, contours and the terrain mesh; simulate and "
                               "analyse need zones)",
                .doc = "Zones, structures and monitors: any OGR vector file (see README, Zones)."});
        g.number("cell_size", &S::cellSize,
                 {.unit = "m", .min = 0, .max = 1000, .minExclusive = true,
                  .doc = "DEM cell size (cell-centre registration)."});
        g.choice("interpolation", &S::interpolation, {"auto", "natural_neighbour", "linear", "sibson_c1"},
                 {.doc = "Surface through the points: natural-neighbour C0, linear TIN, or Sibson C1 clamped to "
                         "the natural neighbours' range; auto: the one of the three with the lowest leave-out RMSE "
                         "(all three are in the terrain summary)."});
        const Key bounds =
            g.numbers("bounds", &S::bounds,
                      {.unit = "m", .defaultText = "the box of the points' convex hull",
                       .doc = "DEM extent `[xmin, ymin, xmax, ymax]` in the terrain CRS; cells outside the hull, "
                              "or in the slivers peeled off its rim, are nodata."});
        g.number("contour_interval", &S::contourInterval,
                 {.unit = "m", .min = 0, .max = 10000, .minExclusive = true,
                  .doc = "Contour interval of contours.gpkg and the preview."});
        g.number("max_cells", &S::maxCells,
                 {.min = 1, .max = 4e8,
                  .doc = "Most DEM grid cells build-terrain accepts (the surface, its rasters and the mesh take about "
                         "64 bytes a cell: 5e7 is about 3 GB); a larger grid is refused before any work, naming "
                         "cell_size."});
        g.number("leave_out_fraction", &S::leaveOutFraction,
                 {.min = 0, .max = 0.5, .minExclusive = true,
                  .doc = "Share of points withheld for the leave-out accuracy check."});
        g.integer("leave_out_seed", &S::leaveOutSeed,
                  {.min = 0, .max = 4294967295.0, .doc = "Seed of the random leave-out selection (reproducible)."});

        g.rule([=](const Check& c, S& s) {
            if (!s.crs.empty() && !Crs::fromUserInput(s.crs, c.where(crs)).isProjected())
                c.fail(crs, "must be a projected CRS in metres (e.g. a UTM zone)");
            if (s.bounds) {
                const auto& b = *s.bounds;
                if (!(b[0] < b[2] && b[1] < b[3]))
                    c.fail(bounds, "expected [xmin, ymin, xmax, ymax] with xmin < xmax and ymin < ymax");
            }
        });
    });
    return g;
}

const ParamGroup<MeshSettings>& meshParameters() {
    static const auto g = declare<MeshSettings>("mesh", [](ParamGroup<MeshSettings>& g) {
        using S = MeshSettings;
        const double inf = std::numeric_limits<double>::infinity();
        g.number("edge_length", &S::edgeLength,
                 {.unit = "m", .min = 0, .max = 1000, .minExclusive = true,
                  .doc = "Terrain triangle edge length along the flow path."});
        g.number("far_edge_length", &S::farEdgeLength,
                 {.unit = "m", .min = 0, .max = 10000,
                  .doc = "Terrain edge length away from the flow path (0 = uniform `mesh.edge_length`)."});
        g.number("flow_path_width", &S::flowPathWidth,
                 {.unit = "m", .min = 0, .max = inf, .minExclusive = true,
                  .doc = "Distance from the centreline within which `mesh.edge_length` applies; the size grows to "
                         "`mesh.far_edge_length` over the same distance again."});
        g.number("structure_edge_length", &S::structureEdgeLength,
                 {.unit = "m", .min = 0, .max = 1000, .minExclusive = true,
                  .doc = "Triangle edge length on check dam and building solids."});
    });
    return g;
}

std::vector<ParamSpec> buildTerrainParameters() { return specsOf(terrainParameters(), meshParameters()); }

}  // namespace sabo
