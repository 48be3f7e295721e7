#include "pipeline/draw/Decorations.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

namespace sabo::draw {

void drawFrame(cairo_t* cr, const MapLayout& l) {
    cairo_new_path(cr);
    cairo_rectangle(cr, l.mapLeft, l.mapTop, l.mapWidth, l.mapHeight);
    setColour(cr, kInk);
    cairo_set_line_width(cr, 1.2);
    cairo_stroke(cr);
    // Coordinate ticks every "nice" distance, about 6 per side, labelled in CRS units.
    const double step = niceFloor(std::max(l.world.width(), l.world.height()) / 6);
    for (double x = std::ceil(l.world.xmin / step) * step; x <= l.world.xmax; x += step) {
        const double px = l.mapLeft + (x - l.world.xmin) * l.scale, y0 = l.mapTop + l.mapHeight;
        cairo_move_to(cr, px, y0);
        cairo_line_to(cr, px, y0 + 6);
        cairo_move_to(cr, px, l.mapTop);
        cairo_line_to(cr, px, l.mapTop - 6);
        cairo_stroke(cr);
        text(cr, fmt::format("{:.0f}", x), px, y0 + 21, 12, kMuted, false, Align::Centre);
    }
    for (double y = std::ceil(l.world.ymin / step) * step; y <= l.world.ymax; y += step) {
        const double py = l.mapTop + (l.world.ymax - y) * l.scale;
        cairo_move_to(cr, l.mapLeft, py);
        cairo_line_to(cr, l.mapLeft - 6, py);
        cairo_move_to(cr, l.mapLeft + l.mapWidth, py);
        cairo_line_to(cr, l.mapLeft + l.mapWidth + 6, py);
        cairo_stroke(cr);
        cairo_save(cr);
        cairo_translate(cr, l.mapLeft - 12, py);
        cairo_rotate(cr, -M_PI / 2);
        text(cr, fmt::format("{:.0f}", y), 0, 0, 12, kMuted, false, Align::Centre);
        cairo_restore(cr);
    }
}

void northArrow(cairo_t* cr, double cx, double top) {
    cairo_new_path(cr);
    cairo_move_to(cr, cx, top + 18);
    cairo_line_to(cr, cx + 14, top + 66);
    cairo_line_to(cr, cx, top + 56);
    cairo_close_path(cr);
    setColour(cr, kInk);
    cairo_fill(cr);
    cairo_move_to(cr, cx, top + 18);
    cairo_line_to(cr, cx - 14, top + 66);
    cairo_line_to(cr, cx, top + 56);
    cairo_close_path(cr);
    cairo_set_source_rgb(cr, 1, 1, 1);
    cairo_fill_preserve(cr);
    setColour(cr, kInk);
    cairo_set_line_width(cr, 1.2);
    cairo_stroke(cr);
    text(cr, "N", cx, top + 14, 16, kInk, true, Align::Centre);
}

void scaleBar(cairo_t* cr, double left, double top, double maxWidth, double scale) {
    const double metres = niceFloor(maxWidth / scale);
    const int parts = 4;
    const double w = metres * scale / parts;
    for (int i = 0; i < parts; ++i) {
        cairo_new_path(cr);
        cairo_rectangle(cr, left + i * w, top, w, 8);
        if (i % 2 == 0) setColour(cr, kInk);
        else cairo_set_source_rgb(cr, 1, 1, 1);
        cairo_fill_preserve(cr);
        setColour(cr, kInk);
        cairo_set_line_width(cr, 1);
        cairo_stroke(cr);
    }
    for (int i = 0; i <= parts; i += 2)
        text(cr, fmt::format("{:g}", metres * i / parts), left + i * w, top + 24, 12, kInk, false, Align::Centre);
    text(cr, "m", left + parts * w + 12, top + 9, 12, kInk);
}

void noDataBackground(cairo_t* cr, const MapLayout& l) {
    cairo_save(cr);
    cairo_rectangle(cr, l.mapLeft, l.mapTop, l.mapWidth, l.mapHeight);
    cairo_clip_preserve(cr);
    cairo_set_source_rgb(cr, 0.97, 0.96, 0.93);
    cairo_fill(cr);
    cairo_set_source_rgba(cr, 0.6, 0.45, 0.45, 0.45);
    cairo_set_line_width(cr, 1);
    for (double d = -l.mapHeight; d < l.mapWidth; d += 12) {
        cairo_move_to(cr, l.mapLeft + d, l.mapTop + l.mapHeight);
        cairo_line_to(cr, l.mapLeft + d + l.mapHeight, l.mapTop);
    }
    cairo_stroke(cr);
    cairo_restore(cr);
}

}  // namespace sabo::draw
