#include "pipeline/Preview.hpp"

#include <cairo.h>
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <memory>
#include <optional>
#include <stdexcept>

namespace sabo {
namespace {

// ---------------------------------------------------------------- layout constants (px)
constexpr int kWidth = 1600;
constexpr double kTitleHeight = 78, kLeftMargin = 86, kBottomMargin = 56, kGap = 34;
constexpr double kPanelWidth = 340, kRightMargin = 20, kMaxMapHeight = 1300;
constexpr double kEntryHeight = 50;  // one legend entry

struct Rgb {
    double r, g, b;
};
// Colour-blind-safe qualitative palette (ColorBrewer Set1), one hue per role.
constexpr Rgb kSource{0.894, 0.102, 0.110}, kSediment{1.0, 0.498, 0.0},
    kStructure{0.596, 0.306, 0.639}, kMonitor{1.0, 0.85, 0.0}, kCentreline{0.03, 0.19, 0.42},
    kContour{0.50, 0.30, 0.12}, kInk{0.1, 0.1, 0.1}, kMuted{0.35, 0.35, 0.35};
constexpr Rgb kAnalysis[] = {{0.216, 0.494, 0.722}, {0.302, 0.686, 0.290}, {0.1, 0.6, 0.6}};

struct CairoDeleter {
    void operator()(cairo_t* cr) const { cairo_destroy(cr); }
    void operator()(cairo_surface_t* s) const { cairo_surface_destroy(s); }
};
using Context = std::unique_ptr<cairo_t, CairoDeleter>;
using Surface = std::unique_ptr<cairo_surface_t, CairoDeleter>;

void setColour(cairo_t* cr, Rgb c, double alpha = 1) { cairo_set_source_rgba(cr, c.r, c.g, c.b, alpha); }

// 1, 2 or 5 times a power of ten, not above `x`.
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

// ---------------------------------------------------------------- text
enum class Align { Left, Centre, Right };

void text(cairo_t* cr, const std::string& s, double x, double y, double size, Rgb colour,
          bool bold = false, Align align = Align::Left, double halo = 0) {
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

// ---------------------------------------------------------------- the map
class MapView {
public:
    MapView(cairo_t* cr, const PreviewLayout& layout) : cr_(cr), l_(layout) {}
    Vec2 px(Vec2 w) const {
        return {l_.mapLeft + (w.x - l_.world.xmin) * l_.scale, l_.mapTop + (l_.world.ymax - w.y) * l_.scale};
    }
    void path(const std::vector<Vec2>& pts, bool closed) const {
        cairo_new_sub_path(cr_);
        for (std::size_t i = 0; i < pts.size(); ++i) {
            const Vec2 p = px(pts[i]);
            if (i == 0) cairo_move_to(cr_, p.x, p.y);
            else cairo_line_to(cr_, p.x, p.y);
        }
        if (closed) cairo_close_path(cr_);
    }
    void clipToFrame() const {
        cairo_rectangle(cr_, l_.mapLeft, l_.mapTop, l_.mapWidth, l_.mapHeight);
        cairo_clip(cr_);
    }
    double scale() const { return l_.scale; }

private:
    cairo_t* cr_;
    const PreviewLayout& l_;
};

void drawHillshade(cairo_t* cr, const PreviewInput& in, const MapView& view) {
    const Heightfield& hs = *in.hillshade;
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

bool isIndex(double level, double interval) {
    if (!(interval > 0)) return false;
    const double k = level / (5 * interval);
    return std::abs(k - std::round(k)) < 1e-6;
}

// Labels an index contour where it is longest, rotated along the line and upright.
void labelContour(cairo_t* cr, const MapView& view, const ContourLine& c) {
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

void drawContours(cairo_t* cr, const PreviewInput& in, const MapView& view) {
    if (!in.contours) return;
    cairo_save(cr);
    view.clipToFrame();
    cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
    for (const ContourLine& c : *in.contours) {
        const bool index = isIndex(c.level, in.contourInterval);
        cairo_new_path(cr);
        view.path(c.points, false);
        setColour(cr, kContour, index ? 0.85 : 0.55);
        cairo_set_line_width(cr, index ? 1.4 : 0.6);
        cairo_stroke(cr);
    }
    for (const ContourLine& c : *in.contours)
        if (isIndex(c.level, in.contourInterval)) labelContour(cr, view, c);
    cairo_restore(cr);
}

// ---------------------------------------------------------------- zones
Rgb zoneColour(const Zone& z, const ZoneSet& zones) {
    switch (z.role) {
    case ZoneRole::Source: return kSource;
    case ZoneRole::Sediment: return kSediment;
    case ZoneRole::Structure: return kStructure;
    case ZoneRole::Monitor: return kMonitor;
    case ZoneRole::Centreline: return kCentreline;
    case ZoneRole::Analysis: break;
    }
    const auto analysis = zones.withRole(ZoneRole::Analysis);
    const auto it = std::find(analysis.begin(), analysis.end(), &z);
    return kAnalysis[static_cast<std::size_t>(it - analysis.begin()) % std::size(kAnalysis)];
}

// A point well inside the polygon for its name: the centroid when it is inside, else the
// middle of the widest inside stretch of the horizontal line through the centroid.
Vec2 labelPoint(const Zone& z) {
    const Ring& outer = z.rings.front();
    const Vec2 o = outer[0];  // local origin: UTM coordinates would cost digits
    double a = 0, cx = 0, cy = 0;
    for (std::size_t i = 0; i < outer.size(); ++i) {
        const Vec2 p = outer[i] - o, q = outer[(i + 1) % outer.size()] - o;
        const double w = cross(p, q);
        a += w;
        cx += w * (p.x + q.x);
        cy += w * (p.y + q.y);
    }
    const Vec2 c = a != 0 ? o + Vec2{cx / (3 * a), cy / (3 * a)} : o;
    if (insidePolygon(z.rings, c)) return c;
    std::vector<double> xs;
    for (const Ring& r : z.rings)
        for (std::size_t i = 0; i < r.size(); ++i) {
            const Vec2 p = r[i], q = r[(i + 1) % r.size()];
            if ((p.y > c.y) != (q.y > c.y)) xs.push_back(p.x + (c.y - p.y) / (q.y - p.y) * (q.x - p.x));
        }
    std::sort(xs.begin(), xs.end());
    Vec2 best = c;
    double widest = -1;
    for (std::size_t i = 1; i < xs.size(); i += 2)
        if (xs[i] - xs[i - 1] > widest) {
            widest = xs[i] - xs[i - 1];
            best = {0.5 * (xs[i] + xs[i - 1]), c.y};
        }
    return best;
}

void arrowHead(cairo_t* cr, Vec2 tip, Vec2 dir, double size) {
    const Vec2 n{-dir.y, dir.x};
    const Vec2 b = tip - size * dir;
    cairo_move_to(cr, tip.x, tip.y);
    cairo_line_to(cr, b.x + 0.5 * size * n.x, b.y + 0.5 * size * n.y);
    cairo_line_to(cr, b.x - 0.5 * size * n.x, b.y - 0.5 * size * n.y);
    cairo_close_path(cr);
    cairo_fill(cr);
}

// The centreline, dashed, with arrowheads every ~120 px pointing downstream.
void drawCentreline(cairo_t* cr, const MapView& view, const Zone& z) {
    const double dash[] = {10, 5};
    cairo_set_dash(cr, dash, 2, 0);
    cairo_set_line_width(cr, 2.2);
    setColour(cr, kCentreline, 0.9);
    cairo_new_path(cr);
    view.path(z.line, false);
    cairo_stroke(cr);
    cairo_set_dash(cr, nullptr, 0, 0);
    std::vector<Vec2> pts;
    for (Vec2 p : z.line) pts.push_back(view.px(p));
    const auto marks = resamplePolyline(pts, 120);
    for (std::size_t i = 1; i < marks.size(); ++i) {
        const Vec2 d = marks[i] - marks[i - 1];
        if (norm(d) > 1e-6) arrowHead(cr, marks[i], (1 / norm(d)) * d, 11);
    }
}

void drawZoneShapes(cairo_t* cr, const MapView& view, const ZoneSet& zones) {
    cairo_save(cr);
    view.clipToFrame();
    cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
    cairo_set_fill_rule(cr, CAIRO_FILL_RULE_EVEN_ODD);  // holes; matches insidePolygon
    // Large areas first so that the source and sediment zones sit on top of analysis areas.
    for (ZoneRole role : {ZoneRole::Analysis, ZoneRole::Sediment, ZoneRole::Source})
        for (const Zone* z : zones.withRole(role)) {
            const Rgb c = zoneColour(*z, zones);
            cairo_new_path(cr);
            for (const Ring& r : z->rings) view.path(r, true);
            setColour(cr, c, role == ZoneRole::Analysis ? 0.22 : 0.40);
            cairo_fill_preserve(cr);
            const double dash[] = {8, 4};
            cairo_set_dash(cr, dash, role == ZoneRole::Analysis ? 2 : 0, 0);
            setColour(cr, c);
            cairo_set_line_width(cr, 2.0);
            cairo_stroke(cr);
            cairo_set_dash(cr, nullptr, 0, 0);
        }
    for (const Zone* z : zones.withRole(ZoneRole::Centreline)) drawCentreline(cr, view, *z);
    for (const Zone* z : zones.withRole(ZoneRole::Structure)) {
        cairo_new_path(cr);
        if (z->kind == GeometryKind::Line) {
            // Drawn at its real thickness where that is visible.
            const double t = z->optionalNumber("thickness_m").value_or(0) * view.scale();
            view.path(z->line, false);
            cairo_set_line_cap(cr, CAIRO_LINE_CAP_BUTT);
            setColour(cr, kInk);
            cairo_set_line_width(cr, std::max(5.0, t) + 2);
            cairo_stroke_preserve(cr);
            setColour(cr, kStructure);
            cairo_set_line_width(cr, std::max(5.0, t));
            cairo_stroke(cr);
        } else {
            for (const Ring& r : z->rings) view.path(r, true);
            setColour(cr, kStructure, 0.75);
            cairo_fill_preserve(cr);
            setColour(cr, kInk);
            cairo_set_line_width(cr, 1.5);
            cairo_stroke(cr);
        }
    }
    for (const Zone* z : zones.withRole(ZoneRole::Monitor)) {
        const Vec2 p = view.px(z->point);
        cairo_new_path(cr);
        cairo_arc(cr, p.x, p.y, 7, 0, 2 * M_PI);
        setColour(cr, kMonitor);
        cairo_fill_preserve(cr);
        setColour(cr, kInk);
        cairo_set_line_width(cr, 1.8);
        cairo_stroke(cr);
        cairo_move_to(cr, p.x - 11, p.y);
        cairo_line_to(cr, p.x + 11, p.y);
        cairo_move_to(cr, p.x, p.y - 11);
        cairo_line_to(cr, p.x, p.y + 11);
        cairo_set_line_width(cr, 1.2);
        cairo_stroke(cr);
    }
    cairo_restore(cr);
}

// Greedy label placement: each name takes the first of its candidate positions that
// overlaps neither an earlier name nor a marker; if none is free, the first candidate.
class LabelPlacer {
public:
    explicit LabelPlacer(cairo_t* cr) : cr_(cr) {}
    void reserve(Vec2 centre, double halfSize) {
        taken_.push_back({centre.x - halfSize, centre.y - halfSize, centre.x + halfSize, centre.y + halfSize});
    }
    // Candidates are (baseline-left) anchor points.
    void place(const std::string& s, const std::vector<Vec2>& candidates, double size, Rgb colour) {
        if (candidates.empty()) return;
        cairo_select_font_face(cr_, "DejaVu Sans", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_BOLD);
        cairo_set_font_size(cr_, size);
        cairo_text_extents_t ext;
        cairo_text_extents(cr_, s.c_str(), &ext);
        auto boxAt = [&](Vec2 p) {
            return Box{p.x + ext.x_bearing - 3, p.y + ext.y_bearing - 3, p.x + ext.x_bearing + ext.width + 3,
                       p.y + ext.y_bearing + ext.height + 3};
        };
        Vec2 chosen = candidates.front();
        for (Vec2 p : candidates)
            if (std::none_of(taken_.begin(), taken_.end(), [&](const Box& b) { return b.overlaps(boxAt(p)); })) {
                chosen = p;
                break;
            }
        taken_.push_back(boxAt(chosen));
        text(cr_, s, chosen.x, chosen.y, size, colour, true, Align::Left, 3.5);
    }
    double width(const std::string& s, double size) const {
        cairo_select_font_face(cr_, "DejaVu Sans", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_BOLD);
        cairo_set_font_size(cr_, size);
        cairo_text_extents_t ext;
        cairo_text_extents(cr_, s.c_str(), &ext);
        return ext.x_advance;
    }

private:
    struct Box {
        double x0, y0, x1, y1;
        bool overlaps(const Box& o) const { return x0 < o.x1 && o.x0 < x1 && y0 < o.y1 && o.y0 < y1; }
    };
    cairo_t* cr_;
    std::vector<Box> taken_;
};

// Anchors around a marker of half-size r at p: right, left, above, below.
std::vector<Vec2> around(Vec2 p, double r, double w, double size) {
    return {{p.x + r + 6, p.y - r - 2}, {p.x + r + 6, p.y + r + size}, {p.x - r - 6 - w, p.y - r - 2},
            {p.x - r - 6 - w, p.y + r + size}, {p.x - w / 2, p.y - r - 6}, {p.x - w / 2, p.y + r + size + 4}};
}

void drawZoneNames(cairo_t* cr, const MapView& view, const ZoneSet& zones) {
    cairo_save(cr);
    view.clipToFrame();
    LabelPlacer labels(cr);
    auto ink = [&](const Zone& z) {  // darker than the fill, readable over it
        const Rgb c = z.role == ZoneRole::Monitor ? kInk : zoneColour(z, zones);
        return Rgb{c.r * 0.6, c.g * 0.6, c.b * 0.6};
    };
    auto pxHalfSize = [&](const Zone& z) {
        const BoundingBox b = z.bounds();
        return 0.5 * std::max(b.width(), b.height()) * view.scale();
    };
    auto isSmall = [&](const Zone& z) { return z.kind == GeometryKind::Polygon && pxHalfSize(z) < 40; };
    // Markers and small footprints are reserved so no name covers them.
    for (const Zone& z : zones.zones) {
        if (z.kind == GeometryKind::Point) labels.reserve(view.px(z.point), 12);
        if (isSmall(z)) labels.reserve(view.px(labelPoint(z)), pxHalfSize(z));
        if (z.role == ZoneRole::Structure && z.kind == GeometryKind::Line) {
            std::vector<Vec2> pts;
            for (Vec2 p : z.line) pts.push_back(view.px(p));
            const auto along = resamplePolyline(pts, 1);
            labels.reserve(along[along.size() / 2], 8);
        }
    }
    // Most constrained first: points, small footprints, lines, then large areas.
    auto order = [&](const Zone& z) {
        return z.kind == GeometryKind::Point ? 0 : isSmall(z) ? 1 : z.kind == GeometryKind::Line ? 2 : 3;
    };
    std::vector<const Zone*> sorted;
    for (const Zone& z : zones.zones) sorted.push_back(&z);
    std::stable_sort(sorted.begin(), sorted.end(), [&](auto* a, auto* b) { return order(*a) < order(*b); });

    for (const Zone* z : sorted) {
        const double size = z->kind == GeometryKind::Polygon && !isSmall(*z) ? 15 : 13;
        const double w = labels.width(z->name, size);
        std::vector<Vec2> candidates;
        if (z->kind == GeometryKind::Point) {
            candidates = around(view.px(z->point), 9, w, size);
        } else if (isSmall(*z)) {
            candidates = around(view.px(labelPoint(*z)), pxHalfSize(*z), w, size);
        } else if (z->kind == GeometryKind::Line) {
            std::vector<Vec2> pts;
            for (Vec2 p : z->line) pts.push_back(view.px(p));
            const auto along = resamplePolyline(pts, 30);
            // Centreline: from its head on; other lines: from their middle outwards.
            std::vector<std::size_t> idx;
            if (z->role == ZoneRole::Centreline)
                for (std::size_t i = 1; i < along.size(); ++i) idx.push_back(i);
            else
                idx = {along.size() / 2, 0, along.size() - 1};
            for (std::size_t i : idx)
                for (Vec2 c : around(along[i], 8, w, size)) candidates.push_back(c);
        } else {
            const Vec2 c = labelPoint(*z);
            for (double dy : {0.0, -24.0, 24.0, -48.0, 48.0})
                for (double dx : {0.0, -60.0, 60.0}) {
                    const Vec2 p = view.px(c) + Vec2{dx, dy};
                    const Vec2 world{c.x + dx / view.scale(), c.y - dy / view.scale()};
                    if (insidePolygon(z->rings, world)) candidates.push_back({p.x - w / 2, p.y + 5});
                }
            if (candidates.empty()) candidates.push_back(view.px(c) + Vec2{-w / 2, 5});
        }
        labels.place(z->name, candidates, size, ink(*z));
    }
    cairo_restore(cr);
}

// ---------------------------------------------------------------- frame, title, panel
void drawFrame(cairo_t* cr, const PreviewLayout& l) {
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

void drawTitle(cairo_t* cr, const PreviewInput& in, const PreviewLayout& l) {
    text(cr, in.title.empty() ? std::string("Terrain and zones") : in.title, l.mapLeft, 36, 24, kInk, true);
    const Heightfield& dem = *in.dem;
    std::string sub = fmt::format("{} ({})   ·   DEM {:g} m cells, {} × {}", dem.crs().label(),
                                  dem.crs().name(), dem.cell(), dem.nx(), dem.ny());
    if (auto r = dem.range()) sub += fmt::format(", elevation {:.0f}–{:.0f} m", r->first, r->second);
    if (in.contourInterval > 0) sub += fmt::format("   ·   contours every {:g} m", in.contourInterval);
    text(cr, sub, l.mapLeft, 62, 14, kMuted);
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

// Alternating black/white bar of a nice length in metres; returns its height.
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

// What the legend says about a zone: its role and the attributes later stages use.
std::string describe(const Zone& z, const Heightfield& dem) {
    auto num = [&](const char* key) { return z.optionalNumber(key); };
    auto word = [&](const char* key) -> std::string {
        auto it = z.attributes.find(key);
        return it != z.attributes.end() && std::holds_alternative<std::string>(it->second)
                   ? std::get<std::string>(it->second) + ", "
                   : "";
    };
    switch (z.role) {
    case ZoneRole::Source:
        return fmt::format("source, {}{} m³", word("material"), num("volume_m3") ? thousands(*num("volume_m3")) : "?");
    case ZoneRole::Sediment:
        return fmt::format("sediment, {}{} m³ solid, n {:g}", word("material"),
                           num("solid_volume_m3") ? thousands(*num("solid_volume_m3")) : "?",
                           num("porosity").value_or(NAN));
    case ZoneRole::Analysis: {
        std::string s = fmt::format("analysis, {} m²", thousands(z.area()));
        if (z.bedSlope) s += fmt::format(", tan θ {:.3f} ({:.1f}°)", *z.bedSlope, std::atan(*z.bedSlope) * 180 / M_PI);
        return s;
    }
    case ZoneRole::Structure: {
        std::string s = fmt::format("structure, {}h {:g} m", word("material"), num("height_m").value_or(NAN));
        if (z.kind == GeometryKind::Line)
            s += fmt::format(", t {:g} m, {:.0f} m long", num("thickness_m").value_or(NAN), polylineLength(z.line));
        return s;
    }
    case ZoneRole::Monitor: {
        std::string s = "monitor";
        if (auto b = num("bed_elevation_m")) s += fmt::format(", bed {:g} m", *b);
        if (auto g = dem.ground(z.point.x, z.point.y)) s += fmt::format(", DEM {:.1f} m", *g);
        return s;
    }
    case ZoneRole::Centreline: {
        std::string s = fmt::format("centreline, {:.0f} m", polylineLength(z.line));
        auto a = dem.ground(z.line.front().x, z.line.front().y), b = dem.ground(z.line.back().x, z.line.back().y);
        if (a && b) s += fmt::format(", {:.0f} → {:.0f} m", *a, *b);
        return s;
    }
    }
    return "";
}

void swatch(cairo_t* cr, const Zone& z, const ZoneSet& zones, double x, double y) {
    const Rgb c = zoneColour(z, zones);
    cairo_new_path(cr);
    if (z.role == ZoneRole::Monitor) {
        cairo_arc(cr, x + 18, y + 11, 7, 0, 2 * M_PI);
        setColour(cr, c);
        cairo_fill_preserve(cr);
        setColour(cr, kInk);
        cairo_set_line_width(cr, 1.8);
        cairo_stroke(cr);
    } else if (z.kind == GeometryKind::Line) {
        cairo_move_to(cr, x + 2, y + 11);
        cairo_line_to(cr, x + 34, y + 11);
        const double dash[] = {10, 5};
        cairo_set_dash(cr, dash, z.role == ZoneRole::Centreline ? 2 : 0, 0);
        setColour(cr, c);
        cairo_set_line_width(cr, z.role == ZoneRole::Centreline ? 2.2 : 5);
        cairo_stroke(cr);
        cairo_set_dash(cr, nullptr, 0, 0);
    } else {
        cairo_rectangle(cr, x + 2, y + 2, 32, 18);
        const bool solid = z.role == ZoneRole::Structure;
        setColour(cr, c, solid ? 0.75 : z.role == ZoneRole::Analysis ? 0.22 : 0.40);
        cairo_fill_preserve(cr);
        setColour(cr, solid ? kInk : c);
        cairo_set_line_width(cr, solid ? 1.5 : 2);
        cairo_stroke(cr);
    }
}

// Where the DEM has no value: off-white with light diagonal hatching, unlike any shade.
void noDataBackground(cairo_t* cr, const PreviewLayout& l) {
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

void drawPanel(cairo_t* cr, const PreviewInput& in, const PreviewLayout& l) {
    const double x = l.panelLeft;
    double y = l.mapTop;
    northArrow(cr, x + 30, y);
    text(cr, "grid north", x + 56, y + 46, 12, kMuted);
    scaleBar(cr, x + 130, y + 30, kPanelWidth - 170, l.scale);
    y += 96;
    text(cr, "Legend", x, y, 17, kInk, true);
    y += 14;
    if (in.zones) {
        for (ZoneRole role : {ZoneRole::Source, ZoneRole::Sediment, ZoneRole::Analysis, ZoneRole::Structure,
                              ZoneRole::Monitor, ZoneRole::Centreline})
            for (const Zone* z : in.zones->withRole(role)) {
                swatch(cr, *z, *in.zones, x, y);
                text(cr, z->name, x + 44, y + 14, 14, kInk, true);
                text(cr, describe(*z, *in.dem), x + 44, y + 32, 12, kMuted);
                y += kEntryHeight;
            }
    }
    if (in.contours && in.contourInterval > 0) {
        for (bool index : {false, true}) {
            cairo_new_path(cr);
            cairo_move_to(cr, x + 2, y + 11);
            cairo_line_to(cr, x + 34, y + 11);
            setColour(cr, kContour, index ? 0.85 : 0.55);
            cairo_set_line_width(cr, index ? 1.4 : 0.8);
            cairo_stroke(cr);
            text(cr, index ? fmt::format("index contour, every {:g} m", 5 * in.contourInterval)
                           : fmt::format("contour, every {:g} m", in.contourInterval),
                 x + 44, y + 15, 12, kInk);
            y += 26;
        }
    }
    {  // the nodata hatching, as on the map
        PreviewLayout box;
        box.mapLeft = x + 2;
        box.mapTop = y + 2;
        box.mapWidth = 32;
        box.mapHeight = 18;
        noDataBackground(cr, box);
        text(cr, "no terrain data", x + 44, y + 15, 12, kInk);
        y += 26;
    }
    y += 12;
    const GridSpec& g = in.dem->grid();
    text(cr, fmt::format("CRS {}", in.dem->crs().label()), x, y + 12, 12, kMuted);
    text(cr, fmt::format("DEM x {:.0f}–{:.0f}, y {:.0f}–{:.0f}", g.xmin, g.xmax(), g.ymin(), g.ymax), x, y + 30,
         12, kMuted);
}

// Height of the panel's content, so the picture is tall enough for the legend.
double panelHeight(const PreviewInput& in) {
    double h = 96 + 14 + 12 + 40 + 26;
    if (in.zones) h += kEntryHeight * in.zones->zones.size();
    if (in.contours && in.contourInterval > 0) h += 52;
    return h;
}

void check(const PreviewInput& in) {
    if (!in.dem || !in.hillshade) throw std::invalid_argument("renderPreview: needs a DEM and its hillshade");
    const GridSpec &a = in.dem->grid(), &b = in.hillshade->grid();
    if (a.nx != b.nx || a.ny != b.ny || a.xmin != b.xmin || a.ymax != b.ymax || a.cell != b.cell)
        throw std::invalid_argument("renderPreview: the hillshade is not on the DEM's grid");
}

}  // namespace

PreviewLayout previewLayout(const PreviewInput& in) {
    check(in);
    PreviewLayout l;
    const GridSpec& g = in.dem->grid();
    l.world.add({g.xmin, g.ymin()});
    l.world.add({g.xmax(), g.ymax});
    if (in.zones)
        for (const Zone& z : in.zones->zones)
            for (Vec2 p : z.vertices()) l.world.add(p);
    l.width = kWidth;
    l.mapLeft = kLeftMargin;
    l.mapTop = kTitleHeight + 10;
    const double maxWidth = kWidth - kLeftMargin - kGap - kPanelWidth - kRightMargin;
    l.scale = std::min(maxWidth / l.world.width(), kMaxMapHeight / l.world.height());
    l.mapWidth = l.world.width() * l.scale;
    l.mapHeight = l.world.height() * l.scale;
    l.panelLeft = l.mapLeft + l.mapWidth + kGap;
    l.height = static_cast<int>(std::ceil(l.mapTop + std::max(l.mapHeight + kBottomMargin, panelHeight(in))));
    return l;
}

void renderPreview(const PreviewInput& in, const std::filesystem::path& pngPath) {
    const PreviewLayout l = previewLayout(in);
    Surface surface(cairo_image_surface_create(CAIRO_FORMAT_ARGB32, l.width, l.height));
    Context ctx(cairo_create(surface.get()));
    cairo_t* cr = ctx.get();
    cairo_set_source_rgb(cr, 1, 1, 1);
    cairo_paint(cr);
    noDataBackground(cr, l);

    const MapView view(cr, l);
    drawHillshade(cr, in, view);
    drawContours(cr, in, view);
    if (in.zones) {
        drawZoneShapes(cr, view, *in.zones);
        drawZoneNames(cr, view, *in.zones);
    }
    drawFrame(cr, l);
    drawTitle(cr, in, l);
    drawPanel(cr, in, l);
    if (cairo_status(cr) != CAIRO_STATUS_SUCCESS)
        throw std::runtime_error(fmt::format("{}: drawing failed: {}", pngPath.string(),
                                             cairo_status_to_string(cairo_status(cr))));

    namespace fs = std::filesystem;
    const fs::path tmp = pngPath.parent_path() / (pngPath.stem().string() + ".partial.png");
    const cairo_status_t st = cairo_surface_write_to_png(surface.get(), tmp.string().c_str());
    if (st != CAIRO_STATUS_SUCCESS) {
        std::error_code ec;
        fs::remove(tmp, ec);
        throw std::runtime_error(fmt::format("{}: cannot write PNG: {}", tmp.string(), cairo_status_to_string(st)));
    }
    fs::rename(tmp, pngPath);
}

}  // namespace sabo
