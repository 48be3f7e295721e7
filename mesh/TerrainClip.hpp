#pragma once
// Clipping plan-view footprints to the part of the terrain that has elevations.
// A user's GIS layer may draw a structure that runs past the edge of the survey
// (the Yohutagawa school does, by about 13 m): only the part over the DEM can be
// meshed or reached by a flow, so that part is kept and the rest reported.
#include "terrain/Geometry.hpp"
#include "terrain/Heightfield.hpp"

#include <optional>

namespace sabo::mesh {

struct ClippedFootprint {
    Ring ring;            // counter-clockwise, open
    double keptArea = 0;  // m2
    double lostArea = 0;  // m2, of the original footprint, off the terrain or in other pieces
    int pieces = 1;       // pieces the clip produced; the largest is kept
};

// Intersection (GEOS through OGR) of the footprint with the DEM's valid area, taken as
// validOutline(dem) inset by half a cell so that every kept point lies inside a valid
// cell (the corner-cut outline strays at most 0.36 cell from the cell edges).
// nullopt when nothing of the footprint is left.
std::optional<ClippedFootprint> clipToValidArea(const Ring& footprint, const Heightfield& dem);

}  // namespace sabo::mesh
