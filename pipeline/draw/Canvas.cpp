#include "pipeline/draw/Canvas.hpp"

#include <fmt/format.h>

#include <cmath>
#include <stdexcept>

namespace sabo::draw {

double niceFloor(double x) {
    const double p = std::pow(10, std::floor(std::log10(x)));
    for (double m : {5.0, 2.0, 1.0})
        if (m * p <= x) return m * p;
    return p;
}

std::string thousands(double v) {
    const std::string digits = fmt::format("{:.0f}", std::abs(v));
    std::string s = v < 0 ? "-" : "";
    for (std::size_t i = 0; i < digits.size(); ++i) {
        if (i > 0 && (digits.size() - i) % 3 == 0) s += ',';
        s += digits[i];
    }
    return s;
}

void text(cairo_t* cr, const std::string& s, double x, double y, double size, Rgb colour,
          bool bold, Align align, double halo) {
    cairo_select_font_face(cr, "DejaVu Sans", CAIRO_FONT_SLANT_NORMAL,
                           bold ? CAIRO_FONT_WEIGHT_BOLD : CAIRO_FONT_WEIGHT_NORMAL);
    cairo_set_font_size(cr, size);
    cairo_text_extents_t ext;
    cairo_text_extents(cr, s.c_str(), &ext);
    const double dx = align == Align::Left ? 0 : align == Align::Centre ? -ext.x_advance / 2 : -ext.x_advance;
    cairo_new_path(cr);
    cairo_move_to(cr, x + dx, y);
    cairo_text_path(cr, s.c_str());
    if (halo > 0) {  // white outline so names stay readable over any terrain
        cairo_set_source_rgba(cr, 1, 1, 1, 0.9);
        cairo_set_line_width(cr, halo);
        cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
        cairo_stroke_preserve(cr);
    }
    setColour(cr, colour);
    cairo_fill(cr);
}

Canvas whiteCanvas(const MapLayout& l) {
    Surface surface(cairo_image_surface_create(CAIRO_FORMAT_ARGB32, l.width, l.height));
    Context ctx(cairo_create(surface.get()));
    cairo_set_source_rgb(ctx.get(), 1, 1, 1);
    cairo_paint(ctx.get());
    return {std::move(surface), std::move(ctx)};
}

void writePng(const Canvas& c, const std::filesystem::path& pngPath) {
    namespace fs = std::filesystem;
    if (cairo_status(c.cr()) != CAIRO_STATUS_SUCCESS)
        throw std::runtime_error(fmt::format("{}: drawing failed: {}", pngPath.string(),
                                             cairo_status_to_string(cairo_status(c.cr()))));
    const fs::path tmp = pngPath.parent_path() / (pngPath.stem().string() + ".partial.png");
    const cairo_status_t st = cairo_surface_write_to_png(c.surface.get(), tmp.string().c_str());
    if (st != CAIRO_STATUS_SUCCESS) {
        std::error_code ec;
        fs::remove(tmp, ec);
        throw std::runtime_error(fmt::format("{}: cannot write PNG: {}", tmp.string(), cairo_status_to_string(st)));
    }
    fs::rename(tmp, pngPath);
}

}  // namespace sabo::draw
