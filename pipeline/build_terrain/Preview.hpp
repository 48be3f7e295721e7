#pragma once
// The build-terrain preview: one PNG in which an engineer checks at a glance that the
// case is set up right — hillshaded terrain with contours, every zone and structure in
// its role's colour with its name, a legend with the key attributes (volumes, porosity,
// heights, bed slopes), a scale bar, a north arrow, coordinate ticks and the CRS.
#include "pipeline/draw/MapLayout.hpp"
#include "terrain/Contours.hpp"
#include "terrain/Geometry.hpp"
#include "terrain/Heightfield.hpp"
#include "terrain/Zones.hpp"

#include <filesystem>
#include <string>
#include <vector>

namespace sabo {

struct PreviewInput {
    const Heightfield* dem = nullptr;
    const Heightfield* hillshade = nullptr;  // 0..255 (0 or NaN = nodata), same grid as dem
    const std::vector<Contour>* contours = nullptr;  // may be null: no contours
    const ZoneSet* zones = nullptr;                      // may be null: terrain only
    std::string title;
    double contourInterval = 0;  // m; every 5th contour is an index contour
};

// Where things go in the picture: the map frame shows the DEM's extent joined with the
// zones' bounds (so a zone hanging off the DEM is visible), the legend panel is on its right.
draw::MapLayout previewLayout(const PreviewInput& in);

// Renders with cairo to `pngPath` (about 1600 px wide), written under a temporary name
// and renamed at the end. Throws std::invalid_argument for a missing DEM/hillshade or a
// hillshade on another grid, std::runtime_error when cairo cannot write the file.
void renderPreview(const PreviewInput& in, const std::filesystem::path& pngPath);

}  // namespace sabo
