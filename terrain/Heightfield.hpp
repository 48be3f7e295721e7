#pragma once
// A regular, north-up elevation grid with its georeferencing: a plain value
// type. Registration is cell-centre: value (i, j) is the elevation at the centre
// of column i, row j, i.e. at (xmin + (i + 0.5) cell, ymax - (j + 0.5) cell).
// Nodata cells hold NaN in memory (GeoTIFF files use `kNodata`).
#include "terrain/Crs.hpp"
#include "terrain/Geometry.hpp"

#include <array>
#include <cmath>
#include <cstddef>
#include <optional>
#include <vector>

namespace sabo {

struct GridSpec {
    double xmin = 0;   // west edge of the grid (m)
    double ymax = 0;   // north edge of the grid (m)
    double cell = 1;   // cell size (m), square cells
    int nx = 0, ny = 0;

    double xmax() const { return xmin + nx * cell; }
    double ymin() const { return ymax - ny * cell; }
    double centreX(int i) const { return xmin + (i + 0.5) * cell; }
    double centreY(int j) const { return ymax - (j + 0.5) * cell; }
    // Smallest grid of `cell` that covers the box, snapped to multiples of cell.
    static GridSpec covering(const BoundingBox& box, double cell);

    // The four cell centres around (x, y) and their bilinear weights, with (x, y)
    // clamped into the box of the centres (so the outer half cell takes the edge
    // values). Shared by sampling, the ground surface and particle deposits.
    struct Stencil {
        int i[4], j[4];
        double w[4];
    };
    Stencil bilinear(double x, double y) const;
    bool contains(double x, double y) const;  // inside the grid's extent (closed, round-off tolerant)
};

class Heightfield {
public:
    static constexpr float kNodata = -9999.0f;

    Heightfield() = default;
    Heightfield(const GridSpec& grid, Crs crs);

    const GridSpec& grid() const { return grid_; }
    const Crs& crs() const { return crs_; }
    int nx() const { return grid_.nx; }
    int ny() const { return grid_.ny; }
    double cell() const { return grid_.cell; }

    float& at(int i, int j) { return z_[index(i, j)]; }
    float at(int i, int j) const { return z_[index(i, j)]; }
    bool valid(int i, int j) const { return !std::isnan(at(i, j)); }
    std::vector<float>& values() { return z_; }
    const std::vector<float>& values() const { return z_; }

    // Bilinear interpolation between cell centres; nullopt outside the grid or
    // where any of the four surrounding centres is nodata.
    std::optional<double> sample(double x, double y) const;
    // The ground surface over the footprint of the valid cells (what a GIS shows):
    // equals sample() wherever that is defined; in the outer half cell and beside
    // nodata, bilinear weights renormalised over the valid surrounding centres.
    // nullopt outside every valid cell's square.
    // It is continuous, defined everywhere in the union of valid cells, and at the grid
    // edge extends the edge values outwards at slope 0.
    std::optional<double> ground(double x, double y) const;
    // True if (x, y) lies in a valid cell (closed squares: an edge or corner shared with
    // a valid cell counts). Stricter than ground(), which reaches half a cell into nodata.
    bool inValidCell(double x, double y) const;
    // Gradient (dz/dx, dz/dy) by central differences at a cell centre.
    std::optional<Vec2> gradient(int i, int j) const;

    std::size_t validCount() const;
    double validArea() const { return validCount() * grid_.cell * grid_.cell; }
    // Min and max of the valid values; nullopt when there are none.
    std::optional<std::pair<double, double>> range() const;
    // GDAL geotransform: {xmin, cell, 0, ymax, 0, -cell}.
    std::array<double, 6> geoTransform() const;

private:
    std::size_t index(int i, int j) const { return static_cast<std::size_t>(j) * grid_.nx + i; }
    GridSpec grid_;
    Crs crs_;
    std::vector<float> z_;
};

}  // namespace sabo
