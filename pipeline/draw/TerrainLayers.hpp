#pragma once
// Terrain layers of a map: hillshade and contours.
#include "pipeline/draw/Canvas.hpp"
#include "terrain/Contours.hpp"
#include "terrain/Heightfield.hpp"

namespace sabo::draw {

// Grey hillshade (0..255, 0 or NaN = nodata left transparent) over the map frame.
void drawHillshade(cairo_t* cr, const Heightfield& hillshade, const MapView& view);
// True for every 5th contour level (an index contour).
bool isIndexContour(double level, double interval);
// Contours, index contours bolder and labelled where they are longest.
void drawContours(cairo_t* cr, const std::vector<Contour>& contours, double interval, const MapView& view);

}  // namespace sabo::draw
