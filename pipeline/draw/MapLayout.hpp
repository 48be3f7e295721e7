#pragma once
// Where things go in a map image (the build-terrain preview, analyse's deposit and hazard
// maps). The map frame shows `world` north-up at `scale` px per CRS unit:
//   pixel x = mapLeft + (x - world.xmin) * scale,
//   pixel y = mapTop + (world.ymax - y) * scale.
#include "terrain/Geometry.hpp"

namespace sabo::draw {

struct MapLayout {
    int width = 0, height = 0;  // image size (px)
    double mapLeft = 0, mapTop = 0, mapWidth = 0, mapHeight = 0;  // map frame (px)
    double panelLeft = 0;       // legend panel to the right of the map
    BoundingBox world;
    double scale = 1;
};

}  // namespace sabo::draw
