#pragma once
// Contour lines of a heightfield (GDAL's marching-squares contour generator) and
// their GeoPackage output.
#include "terrain/Heightfield.hpp"

#include <filesystem>
#include <vector>

namespace sabo {

struct Contour {
    double level = 0;             // elevation (m)
    std::vector<Vec2> points;     // polyline in the heightfield's CRS
};

// Contours at every multiple of `interval` (m) within the DEM's range.
std::vector<Contour> contourLines(const Heightfield& dem, double interval);

// GeoPackage layer "contours" (LineString, field elevation_m), temp name then rename.
void writeContours(const std::vector<Contour>& contours, const Crs& crs, const std::filesystem::path& path);

}  // namespace sabo
