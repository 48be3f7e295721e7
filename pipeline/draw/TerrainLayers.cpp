#include "pipeline/draw/TerrainLayers.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace sabo::draw {

void drawHillshade(cairo_t* cr, const Heightfield& hs, const MapView& view) {
    Surface img(cairo_image_surface_create(CAIRO_FORMAT_ARGB32, hs.nx(), hs.ny()));
    cairo_surface_flush(img.get());
    unsigned char* data = cairo_image_surface_get_data(img.get());
    const int stride = cairo_image_surface_get_stride(img.get());
    for (int j = 0; j < hs.ny(); ++j) {  // row 0 is the northern edge, as in the image
        auto* row = reinterpret_cast<std::uint32_t*>(data + static_cast<std::ptrdiff_t>(j) * stride);
        for (int i = 0; i < hs.nx(); ++i) {
            const float h = hs.at(i, j);
            if (std::isnan(h) || h <= 0) {
                row[i] = 0;  // transparent: the frame's background shows nodata
                continue;
            }
            // Lifted towards white so the translucent zone colours read on dark slopes.
            const auto g = static_cast<std::uint32_t>(std::clamp(70.0 + 0.72 * h, 0.0, 255.0));
            row[i] = 0xFF000000u | g << 16 | g << 8 | g;
        }
    }
    cairo_surface_mark_dirty(img.get());
    const GridSpec& grid = hs.grid();
    const Vec2 corner = view.px({grid.xmin, grid.ymax});
    cairo_save(cr);
    view.clipToFrame();
    cairo_translate(cr, corner.x, corner.y);
    cairo_scale(cr, grid.cell * view.scale(), grid.cell * view.scale());
    cairo_set_source_surface(cr, img.get(), 0, 0);
    cairo_pattern_set_filter(cairo_get_source(cr), CAIRO_FILTER_GOOD);
    cairo_paint(cr);
    cairo_restore(cr);
}

bool isIndexContour(double level, double interval) {
    if (!(interval > 0)) return false;
    const double k = level / (5 * interval);
    return std::abs(k - std::round(k)) < 1e-6;
}

namespace {

// Labels an index contour where it is longest, rotated along the line and upright.
void labelContour(cairo_t* cr, const MapView& view, const Contour& c) {
    std::vector<Vec2> pts;
    for (Vec2 p : c.points) pts.push_back(view.px(p));
    const double len = polylineLength(pts);
    if (len < 180) return;
    double s = 0;
    for (std::size_t i = 1; i < pts.size(); ++i) {
        const double seg = norm(pts[i] - pts[i - 1]);
        if (s + seg >= len / 2 && seg > 0) {
            const Vec2 p = pts[i - 1] + ((len / 2 - s) / seg) * (pts[i] - pts[i - 1]);
            double angle = std::atan2(pts[i].y - pts[i - 1].y, pts[i].x - pts[i - 1].x);
            if (angle > M_PI / 2) angle -= M_PI;
            if (angle < -M_PI / 2) angle += M_PI;
            cairo_save(cr);
            cairo_translate(cr, p.x, p.y);
            cairo_rotate(cr, angle);
            text(cr, fmt::format("{:g}", c.level), 0, 4, 11, kContour, false, Align::Centre, 3);
            cairo_restore(cr);
            return;
        }
        s += seg;
    }
}

}  // namespace

void drawContours(cairo_t* cr, const std::vector<Contour>& contours, double interval, const MapView& view) {
    cairo_save(cr);
    view.clipToFrame();
    cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
    for (const Contour& c : contours) {
        const bool index = isIndexContour(c.level, interval);
        cairo_new_path(cr);
        view.path(c.points, false);
        setColour(cr, kContour, index ? 0.85 : 0.55);
        cairo_set_line_width(cr, index ? 1.4 : 0.6);
        cairo_stroke(cr);
    }
    for (const Contour& c : contours)
        if (isIndexContour(c.level, interval)) labelContour(cr, view, c);
    cairo_restore(cr);
}

}  // namespace sabo::draw
