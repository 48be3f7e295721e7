#pragma once
// Map furniture: frame with coordinate ticks, north arrow, scale bar, nodata hatching.
#include "pipeline/draw/Canvas.hpp"

namespace sabo::draw {

// The map frame's outline with ticks and labels every "nice" distance in CRS units.
void drawFrame(cairo_t* cr, const MapLayout& l);
// A north arrow whose tip is 18 px below `top`, centred on cx.
void northArrow(cairo_t* cr, double cx, double top);
// Alternating black/white bar of a nice length in metres, at most maxWidth px.
void scaleBar(cairo_t* cr, double left, double top, double maxWidth, double scale);
// Where the DEM has no value: off-white with light diagonal hatching, unlike any shade.
void noDataBackground(cairo_t* cr, const MapLayout& l);

}  // namespace sabo::draw
