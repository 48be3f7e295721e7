#pragma once
// Rasters derived from a heightfield: slope and hillshade, from the gradient by
// central differences (Heightfield::gradient).
#include "terrain/Heightfield.hpp"

namespace sabo {

// Slope angle in degrees, atan(|grad z|); NaN where the DEM is nodata.
Heightfield slopeDegrees(const Heightfield& dem);

// Analytical hillshade, 1..255 (0 is nodata), after Burrough & McDonnell (1998):
// shade = cos(zenith) cos(slope) + sin(zenith) sin(slope) cos(azimuth - aspect).
Heightfield hillshade(const Heightfield& dem, double azimuthDeg = 315.0, double altitudeDeg = 45.0);

}  // namespace sabo
