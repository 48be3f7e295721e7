#pragma once
// Zones and structures on a map, in their role's colour, with their names.
#include "pipeline/draw/Canvas.hpp"
#include "terrain/Zones.hpp"

namespace sabo::draw {

// The role's colour; analysis zones cycle through their own hues.
Rgb zoneColour(const Zone& z, const ZoneSet& zones);
// Areas (translucent), the centreline with arrows, structures and monitors.
void drawZoneShapes(cairo_t* cr, const MapView& view, const ZoneSet& zones);
// Names placed greedily so that none covers another or a marker.
void drawZoneNames(cairo_t* cr, const MapView& view, const ZoneSet& zones);

}  // namespace sabo::draw
