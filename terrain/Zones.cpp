#include "terrain/Zones.hpp"

#include "core/Error.hpp"
#include "terrain/gdal/Gdal.hpp"

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <functional>
#include <memory>
#include <set>

namespace sabo {

// ---------------------------------------------------------------- roles, kinds
namespace {

constexpr std::array<std::pair<ZoneRole, const char*>, 9> kRoles{{
    {ZoneRole::Source, "source"},
    {ZoneRole::Sediment, "sediment"},
    {ZoneRole::Analysis, "analysis"},
    {ZoneRole::Structure, "structure"},
    {ZoneRole::Monitor, "monitor"},
    {ZoneRole::Centreline, "centreline"},
    {ZoneRole::ObservedExtent, "observed_extent"},
    {ZoneRole::ObservedDeposit, "observed_deposit"},
    {ZoneRole::Section, "section"},
}};

std::string allowedRoles() {
    std::string s;
    for (const auto& [role, name] : kRoles) s += (s.empty() ? "" : ", ") + std::string(name);
    return s;
}

std::string lowerTrimmed(const std::string& text) {
    std::string s;
    for (char c : text)
        if (!std::isspace(static_cast<unsigned char>(c)))
            s += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return s;
}

bool fitsRole(ZoneRole role, GeometryKind kind) {
    switch (role) {
    case ZoneRole::Source:
    case ZoneRole::Sediment:
    case ZoneRole::Analysis:
    case ZoneRole::ObservedExtent:
    case ZoneRole::ObservedDeposit: return kind == GeometryKind::Polygon;
    case ZoneRole::Structure: return kind != GeometryKind::Point;
    case ZoneRole::Monitor: return kind == GeometryKind::Point;
    case ZoneRole::Centreline:
    case ZoneRole::Section: return kind == GeometryKind::Line;
    }
    return false;
}

const char* expectedGeometry(ZoneRole role) {
    switch (role) {
    case ZoneRole::Monitor: return "a point";
    case ZoneRole::Centreline:
    case ZoneRole::Section: return "a line";
    case ZoneRole::Structure: return "a line (wall, dam crest) or a polygon (footprint)";
    default: return "a polygon";
    }
}

std::string prefix(const Zone& z) { return fmt::format("{}: feature '{}'", z.source, z.name); }

}  // namespace

std::string toString(ZoneRole role) {
    for (const auto& [r, name] : kRoles)
        if (r == role) return name;
    return "unknown";
}

std::optional<ZoneRole> zoneRoleFromString(const std::string& text) {
    const std::string key = lowerTrimmed(text);
    for (const auto& [role, name] : kRoles)
        if (key == name) return role;
    return std::nullopt;
}

std::string toString(GeometryKind kind) {
    switch (kind) {
    case GeometryKind::Point: return "point";
    case GeometryKind::Line: return "line";
    case GeometryKind::Polygon: return "polygon";
    }
    return "unknown";
}

// ---------------------------------------------------------------- Zone, ZoneSet
std::optional<double> Zone::optionalNumber(const std::string& key) const {
    auto it = attributes.find(key);
    if (it == attributes.end()) return std::nullopt;
    if (const double* v = std::get_if<double>(&it->second)) return *v;
    // Text exports (CSV) carry numbers as strings: accept them when they parse fully.
    const std::string& s = std::get<std::string>(it->second);
    char* end = nullptr;
    const double v = std::strtod(s.c_str(), &end);
    if (!s.empty() && end && *end == '\0' && std::isfinite(v)) return v;
    throw InputError(fmt::format("{}: {} must be a number (got '{}')", prefix(*this), key, s));
}

double Zone::number(const std::string& key) const {
    auto v = optionalNumber(key);
    if (!v) throw InputError(fmt::format("{}: {} is missing", prefix(*this), key));
    return *v;
}

double Zone::area() const {
    if (kind != GeometryKind::Polygon || rings.empty()) return 0;
    double a = std::abs(signedArea(rings[0]));
    for (std::size_t i = 1; i < rings.size(); ++i) a -= std::abs(signedArea(rings[i]));
    return a;
}

std::optional<Vec2> Zone::selfIntersection() const {
    if (kind != GeometryKind::Polygon) return std::nullopt;
    struct Edge { Vec2 a, b; std::size_t ring, index; };
    std::vector<Edge> edges;
    for (std::size_t r = 0; r < rings.size(); ++r)
        for (std::size_t i = 0; i < rings[r].size(); ++i)
            edges.push_back({rings[r][i], rings[r][(i + 1) % rings[r].size()], r, i});
    // Brute force over edge pairs: digitised zones have a few hundred vertices at most.
    for (std::size_t p = 0; p < edges.size(); ++p)
        for (std::size_t q = p + 1; q < edges.size(); ++q) {
            const Edge &e = edges[p], &f = edges[q];
            if (e.ring == f.ring) {  // neighbours share a vertex, not a crossing
                const std::size_t n = rings[e.ring].size();
                if (f.index == e.index + 1 || (e.index == 0 && f.index == n - 1)) continue;
            }
            const Vec2 d = e.b - e.a, g = f.b - f.a;
            const double den = cross(d, g);
            if (den == 0) continue;
            const double t = cross(f.a - e.a, g) / den, u = cross(f.a - e.a, d) / den;
            if (t >= 0 && t <= 1 && u >= 0 && u <= 1) return e.a + t * d;
        }
    return std::nullopt;
}

std::vector<Vec2> Zone::vertices() const {
    switch (kind) {
    case GeometryKind::Point: return {point};
    case GeometryKind::Line: return line;
    case GeometryKind::Polygon: break;
    }
    std::vector<Vec2> all;
    for (const Ring& r : rings) all.insert(all.end(), r.begin(), r.end());
    return all;
}

BoundingBox Zone::bounds() const {
    BoundingBox box;
    for (Vec2 p : vertices()) box.add(p);
    return box;
}

const Zone* ZoneSet::find(const std::string& name) const {
    for (const Zone& z : zones)
        if (z.name == name) return &z;
    return nullptr;
}

std::vector<const Zone*> ZoneSet::withRole(ZoneRole role) const {
    std::vector<const Zone*> out;
    for (const Zone& z : zones)
        if (z.role == role) out.push_back(&z);
    return out;
}

// ---------------------------------------------------------------- reading
namespace {

// OGR hands coordinates in the layer's data-axis order. All file drivers we know use
// x = easting/longitude, but a layer may declare the authority order (lat, lon):
// then x is the north axis and must be swapped before CrsTransform (GIS order).
bool dataAxesSwapped(const OGRSpatialReference& srs) {
    const std::vector<int>& mapping = srs.GetDataAxisToSRSAxisMapping();
    if (mapping.size() < 2) return false;
    OGRAxisOrientation orientation = OAO_Other;
    srs.GetAxis(nullptr, std::abs(mapping[0]) - 1, &orientation);
    return orientation == OAO_North || orientation == OAO_South;
}

std::vector<Vec2> readPoints(const OGRSimpleCurve& curve, bool swap) {
    std::vector<Vec2> pts;
    pts.reserve(curve.getNumPoints());
    for (int i = 0; i < curve.getNumPoints(); ++i) {
        Vec2 p{curve.getX(i), curve.getY(i)};
        if (swap) std::swap(p.x, p.y);
        if (pts.empty() || p.x != pts.back().x || p.y != pts.back().y) pts.push_back(p);
    }
    return pts;
}

// Fills z.kind and the geometry from an OGR geometry (single part only).
void readGeometry(Zone& z, const OGRGeometry* geom, bool swap) {
    if (!geom || geom->IsEmpty())
        throw InputError(fmt::format("{} has no geometry", prefix(z)));
    std::unique_ptr<OGRGeometry> linear;
    if (geom->hasCurveGeometry()) {  // arcs (GPKG curves): approximate by segments
        linear.reset(geom->getLinearGeometry());
        geom = linear.get();
    }
    OGRwkbGeometryType type = wkbFlatten(geom->getGeometryType());
    if (OGR_GT_IsSubClassOf(type, wkbGeometryCollection)) {
        const auto* parts = geom->toGeometryCollection();
        if (parts->getNumGeometries() != 1)
            throw InputError(fmt::format("{}: geometry is a {} with {} parts; expected a single part",
                                         prefix(z), geom->getGeometryName(),
                                         parts->getNumGeometries()));
        geom = parts->getGeometryRef(0);
        type = wkbFlatten(geom->getGeometryType());
    }
    if (type == wkbPoint) {
        const auto* p = geom->toPoint();
        z.kind = GeometryKind::Point;
        z.point = swap ? Vec2{p->getY(), p->getX()} : Vec2{p->getX(), p->getY()};
    } else if (type == wkbLineString) {
        z.kind = GeometryKind::Line;
        z.line = readPoints(*geom->toLineString(), swap);
        if (z.line.size() < 2)
            throw InputError(fmt::format("{}: line has fewer than 2 distinct vertices", prefix(z)));
    } else if (type == wkbPolygon) {
        z.kind = GeometryKind::Polygon;
        for (const OGRLinearRing* ring : *geom->toPolygon()) {
            Ring r = openRing(readPoints(*ring, swap));
            if (r.size() < 3)
                throw InputError(fmt::format("{}: polygon ring has fewer than 3 distinct vertices",
                                             prefix(z)));
            z.rings.push_back(std::move(r));
        }
    } else {
        throw InputError(fmt::format("{}: unsupported geometry type {}", prefix(z),
                                     geom->getGeometryName()));
    }
}

// Outer ring counter-clockwise, holes clockwise (the meshing convention); fails on
// zero-area polygons.
void orientRings(Zone& z) {
    for (std::size_t i = 0; i < z.rings.size(); ++i) {
        const double a = signedArea(z.rings[i]);
        if (a == 0)
            throw InputError(fmt::format("{}: polygon ring {} has zero area", prefix(z), i));
        if ((i == 0) != (a > 0)) std::reverse(z.rings[i].begin(), z.rings[i].end());
    }
}

void forEachVertex(Zone& z, const std::function<void(Vec2&)>& f) {
    f(z.point);
    for (Vec2& p : z.line) f(p);
    for (Ring& r : z.rings)
        for (Vec2& p : r) f(p);
}

void checkLonLat(Zone& z, const Crs& layerCrs) {
    forEachVertex(z, [&](Vec2& p) {
        if (std::abs(p.x) > 180 || std::abs(p.y) > 90)
            throw InputError(fmt::format(
                "{}: coordinate ({}, {}) is not longitude/latitude, but the layer's CRS is {} "
                "(GeoJSON coordinates are always WGS 84 lon/lat, RFC 7946; export projected "
                "coordinates to GeoPackage or shapefile instead)",
                prefix(z), p.x, p.y, layerCrs.label()));
    });
}

void reproject(Zone& z, const CrsTransform& transform) {
    std::vector<double> xs, ys;
    forEachVertex(z, [&](Vec2& p) { xs.push_back(p.x); ys.push_back(p.y); });
    transform.apply(xs, ys);
    std::size_t k = 0;
    forEachVertex(z, [&](Vec2& p) { p = {xs[k], ys[k]}; ++k; });
}

AttributeValue fieldValue(const OGRFeature& feat, int i) {
    switch (feat.GetFieldDefnRef(i)->GetType()) {
    case OFTInteger:
    case OFTInteger64:
    case OFTReal: return feat.GetFieldAsDouble(i);
    default: return std::string(feat.GetFieldAsString(i));
    }
}

Zone readFeature(const OGRFeature& feat, const std::string& file, const std::string& layerName) {
    Zone z;
    z.source = file;
    const std::string where = fmt::format("{}: layer '{}': feature #{}", file, layerName,
                                          static_cast<long long>(feat.GetFID()));
    std::optional<std::string> role;
    for (int i = 0; i < feat.GetFieldCount(); ++i) {
        if (!feat.IsFieldSetAndNotNull(i)) continue;
        const std::string key = feat.GetFieldDefnRef(i)->GetNameRef();
        const std::string lkey = lowerTrimmed(key);
        if (lkey == "name") z.name = feat.GetFieldAsString(i);
        else if (lkey == "role") role = feat.GetFieldAsString(i);
        else z.attributes[key] = fieldValue(feat, i);
    }
    if (z.name.empty())
        throw InputError(fmt::format("{} has no 'name' (every feature needs a unique name and a "
                                     "role: {})", where, allowedRoles()));
    if (!role)
        throw InputError(fmt::format("{} has no 'role' (expected one of: {})", prefix(z),
                                     allowedRoles()));
    auto parsed = zoneRoleFromString(*role);
    if (!parsed)
        throw InputError(fmt::format("{}: unknown role '{}' (expected one of: {})", prefix(z),
                                     *role, allowedRoles()));
    z.role = *parsed;
    return z;
}

}  // namespace

ZoneSet readZones(const std::filesystem::path& path, const Crs& target) {
    ZoneSet set;
    set.source = path.string();
    set.crs = target;
    gdal::DatasetPtr ds = gdal::openVector(set.source);
    for (OGRLayer* layer : ds->GetLayers()) {
        const std::string layerName = layer->GetName();
        const OGRSpatialReference* srs = layer->GetSpatialRef();
        if (!srs)
            throw InputError(fmt::format(
                "{}: layer '{}' has no CRS; assign one in your GIS (e.g. EPSG:32652) or add a "
                ".prj file", set.source, layerName));
        char* wkt = nullptr;
        const char* opts[] = {"FORMAT=WKT2_2018", nullptr};
        srs->exportToWkt(&wkt, opts);
        const Crs layerCrs = Crs::fromWkt(wkt ? wkt : "");
        CPLFree(wkt);
        const bool swap = dataAxesSwapped(*srs);
        const bool geographic = srs->IsGeographic();
        std::optional<CrsTransform> transform;
        if (!layerCrs.sameAs(target)) transform.emplace(layerCrs, target);

        layer->ResetReading();
        for (auto& feat : *layer) {
            Zone z = readFeature(*feat, set.source, layerName);
            readGeometry(z, feat->GetGeometryRef(), swap);
            if (!fitsRole(z.role, z.kind))
                throw InputError(fmt::format("{}: role '{}' needs {} (got a {})", prefix(z),
                                             toString(z.role), expectedGeometry(z.role),
                                             toString(z.kind)));
            if (geographic) checkLonLat(z, layerCrs);
            if (transform) reproject(z, *transform);
            if (z.kind == GeometryKind::Polygon) orientRings(z);
            if (auto x = z.selfIntersection())
                spdlog::warn("{}: the polygon crosses itself at ({:.1f}, {:.1f}); its area and "
                             "inside tests follow the even-odd rule: check the ring in your GIS",
                             prefix(z), x->x, x->y);
            if (set.find(z.name))
                throw InputError(fmt::format("{}: feature name '{}' is used more than once; names "
                                             "must be unique", set.source, z.name));
            set.zones.push_back(std::move(z));
        }
    }
    if (set.zones.empty()) throw InputError(fmt::format("{}: contains no features", set.source));
    spdlog::info("{}: {} zones read, reprojected to {}", set.source, set.zones.size(),
                 target.label());
    return set;
}

// ---------------------------------------------------------------- validation
namespace {

std::string names(const std::vector<const Zone*>& zs) {
    std::string s;
    for (const Zone* z : zs) s += (s.empty() ? "'" : ", '") + z->name + "'";
    return s;
}

void requirePositive(const Zone& z, const std::string& key) {
    const double v = z.number(key);
    if (!(v > 0)) throw InputError(fmt::format("{}: {} must be > 0 (got {})", prefix(z), key, v));
}

// Points along the zone's outline every `step`, vertices included.
std::vector<Vec2> outlinePoints(const Zone& z, double step) {
    if (z.kind == GeometryKind::Point) return {z.point};
    if (z.kind == GeometryKind::Line) return densifyPolyline(z.line, false, step);
    std::vector<Vec2> out;
    for (const Ring& r : z.rings) {
        auto pts = densifyPolyline(r, true, step);
        out.insert(out.end(), pts.begin(), pts.end());
    }
    return out;
}

}  // namespace

std::optional<Vec2> firstPointOffTerrain(const Zone& z, const Heightfield& dem) {
    for (Vec2 p : outlinePoints(z, dem.cell()))
        if (!dem.inValidCell(p.x, p.y)) return p;
    return std::nullopt;
}

namespace {

void requireOnTerrain(const Zone& z, const Heightfield& dem) {
    const GridSpec& g = dem.grid();
    if (auto off = firstPointOffTerrain(z, dem); off) {
        const Vec2 p = *off;
        throw InputError(fmt::format(
            "{}: point ({:.1f}, {:.1f}) is off the terrain: it is in no valid DEM cell "
            "(the DEM spans x {:.1f}..{:.1f}, y {:.1f}..{:.1f} in {}, nodata outside the points' outline)",
            prefix(z), p.x, p.y, g.xmin, g.xmax(), g.ymin(), g.ymax, dem.crs().label()));
    }
}

}  // namespace

void validateZones(const ZoneSet& zones, const Heightfield& dem, bool forRun) {
    const std::string& file = zones.source;
    if (!dem.crs().empty() && !zones.crs.empty() && !zones.crs.sameAs(dem.crs()))
        throw InputError(fmt::format("{}: zones are in {} but the DEM is in {}", file,
                                     zones.crs.label(), dem.crs().label()));

    const auto sources = zones.withRole(ZoneRole::Source);
    if (sources.size() > 1 || (forRun && sources.empty()))
        throw InputError(fmt::format(
            "{}: {} zones with role 'source' ({}); expected exactly one polygon with volume_m3 > 0",
            file, sources.size(), sources.empty() ? "none" : names(sources)));
    if (!sources.empty()) requirePositive(*sources[0], "volume_m3");

    const auto sediments = zones.withRole(ZoneRole::Sediment);
    if (forRun && sediments.empty())
        throw InputError(fmt::format("{}: no zone with role 'sediment'; expected at least one "
                                     "polygon with solid_volume_m3 > 0 and 0 < porosity < 1", file));
    for (const Zone* z : sediments) {
        requirePositive(*z, "solid_volume_m3");
        const double n = z->number("porosity");
        if (!(n > 0 && n < 1))
            throw InputError(fmt::format("{}: porosity must be between 0 and 1, exclusive (got {})",
                                         prefix(*z), n));
    }
    for (const Zone* z : zones.withRole(ZoneRole::Structure)) {
        requirePositive(*z, "height_m");
        if (z->kind == GeometryKind::Line) requirePositive(*z, "thickness_m");
    }
    if (forRun && zones.withRole(ZoneRole::Monitor).empty())
        throw InputError(fmt::format("{}: no zone with role 'monitor'; expected at least one point "
                                     "(e.g. the erosion monitoring point)", file));
    const auto centrelines = zones.withRole(ZoneRole::Centreline);
    if (centrelines.size() > 1)
        throw InputError(fmt::format("{}: {} zones with role 'centreline' ({}); expected at most one",
                                     file, centrelines.size(), names(centrelines)));

    for (const Zone& z : zones.zones) requireOnTerrain(z, dem);

    // Suspicious but usable: say so, do not stop.
    for (const Zone* m : zones.withRole(ZoneRole::Monitor)) {
        auto declared = m->optionalNumber("bed_elevation_m");
        auto ground = dem.ground(m->point.x, m->point.y);
        // 2 m: beyond the scatter of a 10 m DEM on a channel bed, the point is misplaced.
        if (declared && ground && std::abs(*declared - *ground) > 2.0)
            spdlog::warn("{}: bed_elevation_m is {} but the DEM gives {:.2f} m there", prefix(*m),
                         *declared, *ground);
    }
    for (const Zone* c : centrelines) {
        auto z0 = dem.ground(c->line.front().x, c->line.front().y);
        auto z1 = dem.ground(c->line.back().x, c->line.back().y);
        if (z0 && z1 && *z0 < *z1)
            spdlog::warn("{}: the centreline runs uphill ({:.1f} m -> {:.1f} m); it should start at "
                         "the source head", prefix(*c), *z0, *z1);
    }
}

// ---------------------------------------------------------------- bed slopes
namespace {

struct Stretch {
    double s0, s1;  // arc length along the line
    Vec2 p0, p1;
};

// Stretches of `line` inside the polygon: each segment is split at its crossings with
// every ring edge and the pieces are classified by their midpoint (even-odd rule).
std::vector<Stretch> insideStretches(const std::vector<Vec2>& line, const std::vector<Ring>& rings) {
    std::vector<Stretch> out;
    double s = 0;
    std::vector<double> ts;
    for (std::size_t k = 1; k < line.size(); ++k) {
        const Vec2 a = line[k - 1], b = line[k], ab = b - a;
        const double len = norm(ab);
        ts.assign({0.0, 1.0});
        for (const Ring& r : rings)
            for (std::size_t i = 0; i < r.size(); ++i) {
                const Vec2 c = r[i], cd = r[(i + 1) % r.size()] - c;
                const double den = cross(ab, cd);
                if (den == 0) continue;  // parallel: the midpoint test decides
                const double t = cross(c - a, cd) / den, u = cross(c - a, ab) / den;
                if (t > 0 && t < 1 && u >= 0 && u <= 1) ts.push_back(t);
            }
        std::sort(ts.begin(), ts.end());
        for (std::size_t i = 1; i < ts.size(); ++i) {
            const double t0 = ts[i - 1], t1 = ts[i];
            if (t1 - t0 <= 1e-12) continue;
            if (!insidePolygon(rings, a + (0.5 * (t0 + t1)) * ab)) continue;
            const Stretch st{s + t0 * len, s + t1 * len, a + t0 * ab, a + t1 * ab};
            if (!out.empty() && std::abs(out.back().s1 - st.s0) < 1e-9) {
                out.back().s1 = st.s1;
                out.back().p1 = st.p1;
            } else {
                out.push_back(st);
            }
        }
        s += len;
    }
    return out;
}

}  // namespace

void computeBedSlopes(ZoneSet& zones, const Heightfield& dem) {
    const auto centrelines = zones.withRole(ZoneRole::Centreline);
    if (centrelines.empty()) {
        const auto analysis = zones.withRole(ZoneRole::Analysis);
        if (!analysis.empty())
            throw InputError(fmt::format("{}: no zone with role 'centreline', but the bed slopes of "
                                         "the analysis zones ({}) are measured along it; add the "
                                         "thalweg as a line, source head first", zones.source,
                                         names(analysis)));
        if (!zones.withRole(ZoneRole::Sediment).empty())
            spdlog::warn("{}: no centreline: sediment zones get no bed slope", zones.source);
        return;
    }
    const Zone& centre = *centrelines.front();
    for (Zone& z : zones.zones) {
        if (z.role != ZoneRole::Analysis && z.role != ZoneRole::Sediment) continue;
        z.bedSlope.reset();
        z.thalwegLength = z.elevationDrop = 0;
        const auto stretches = insideStretches(centre.line, z.rings);
        if (stretches.empty()) {
            spdlog::warn("{}: the centreline '{}' does not cross this zone; it gets no bed slope",
                         prefix(z), centre.name);
            continue;
        }
        if (stretches.size() > 1)
            spdlog::warn("{}: the centreline leaves and re-enters the zone {} times; the slope is "
                         "taken from first entry to last exit", prefix(z), stretches.size() - 1);
        const Vec2 entry = stretches.front().p0, exit = stretches.back().p1;
        auto z0 = dem.ground(entry.x, entry.y), z1 = dem.ground(exit.x, exit.y);
        if (!z0 || !z1)
            throw InputError(fmt::format("{}: the centreline enters at ({:.1f}, {:.1f}) and leaves "
                                         "at ({:.1f}, {:.1f}) but the DEM has no elevation there",
                                         prefix(z), entry.x, entry.y, exit.x, exit.y));
        // Drop and length refer to the same path: along the centreline from entry to exit.
        z.thalwegLength = stretches.back().s1 - stretches.front().s0;
        z.elevationDrop = *z0 - *z1;
        z.bedSlope = z.elevationDrop / z.thalwegLength;
        if (*z.bedSlope <= 0)
            spdlog::warn("{}: the centreline rises through the zone (drop {:.2f} m): bed slope {:.4f}",
                         prefix(z), z.elevationDrop, *z.bedSlope);
        spdlog::info("{}: bed slope {:.4f} ({:.1f} deg): drop {:.2f} m over {:.1f} m of thalweg",
                     prefix(z), *z.bedSlope, std::atan(*z.bedSlope) * 180 / M_PI, z.elevationDrop,
                     z.thalwegLength);
    }
}

// ---------------------------------------------------------------- writing
namespace {

const std::set<std::string> kDerivedFields{"name", "role", "area_m2", "bed_slope",
                                           "thalweg_length_m", "elevation_drop_m"};

void check(OGRErr err, const std::string& what, const std::string& path) {
    if (err != OGRERR_NONE)
        throw std::runtime_error(fmt::format("{}: cannot {}: {}", path, what, gdal::takeLastError()));
}

void addField(OGRLayer* layer, const std::string& name, OGRFieldType type, const std::string& path) {
    OGRFieldDefn fd(name.c_str(), type);
    check(layer->CreateField(&fd), "create field " + name, path);
}

std::unique_ptr<OGRGeometry> toOgr(const Zone& z) {
    if (z.kind == GeometryKind::Point) return std::make_unique<OGRPoint>(z.point.x, z.point.y);
    if (z.kind == GeometryKind::Line) {
        auto ls = std::make_unique<OGRLineString>();
        for (Vec2 p : z.line) ls->addPoint(p.x, p.y);
        return ls;
    }
    auto poly = std::make_unique<OGRPolygon>();
    for (const Ring& r : z.rings) {
        OGRLinearRing ring;
        for (Vec2 p : r) ring.addPoint(p.x, p.y);
        ring.closeRings();
        poly->addRing(&ring);
    }
    return poly;
}

void writeLayer(GDALDataset& ds, const std::vector<const Zone*>& zs, GeometryKind kind,
                OGRSpatialReference* srs, const std::string& path) {
    static const std::map<GeometryKind, std::pair<const char*, OGRwkbGeometryType>> kLayers{
        {GeometryKind::Polygon, {"zones_polygons", wkbPolygon}},
        {GeometryKind::Line, {"zones_lines", wkbLineString}},
        {GeometryKind::Point, {"zones_points", wkbPoint}}};
    const auto& [layerName, geomType] = kLayers.at(kind);
    OGRLayer* layer = ds.CreateLayer(layerName, srs, geomType, nullptr);
    if (!layer)
        throw std::runtime_error(fmt::format("{}: cannot create layer {}: {}", path, layerName,
                                             gdal::takeLastError()));
    // Attribute schema: the union of keys; Real only when every value is a number.
    std::map<std::string, bool> numeric;
    for (const Zone* z : zs)
        for (const auto& [key, value] : z->attributes) {
            if (kDerivedFields.count(lowerTrimmed(key))) continue;
            auto [it, fresh] = numeric.emplace(key, true);
            it->second = it->second && std::holds_alternative<double>(value);
        }
    addField(layer, "name", OFTString, path);
    addField(layer, "role", OFTString, path);
    for (const auto& [key, isNumber] : numeric)
        addField(layer, key, isNumber ? OFTReal : OFTString, path);
    const bool polygons = kind == GeometryKind::Polygon;
    if (polygons)
        for (const char* f : {"area_m2", "bed_slope", "thalweg_length_m", "elevation_drop_m"})
            addField(layer, f, OFTReal, path);

    for (const Zone* z : zs) {
        OGRFeature feat(layer->GetLayerDefn());
        feat.SetField("name", z->name.c_str());
        feat.SetField("role", toString(z->role).c_str());
        for (const auto& [key, value] : z->attributes) {
            if (!numeric.count(key)) continue;
            if (const double* v = std::get_if<double>(&value)) {
                if (numeric.at(key)) feat.SetField(key.c_str(), *v);
                else feat.SetField(key.c_str(), fmt::format("{}", *v).c_str());
            } else {
                feat.SetField(key.c_str(), std::get<std::string>(value).c_str());
            }
        }
        if (polygons) {
            feat.SetField("area_m2", z->area());
            if (z->bedSlope) {
                feat.SetField("bed_slope", *z->bedSlope);
                feat.SetField("thalweg_length_m", z->thalwegLength);
                feat.SetField("elevation_drop_m", z->elevationDrop);
            }
        }
        feat.SetGeometryDirectly(toOgr(*z).release());
        check(layer->CreateFeature(&feat), "write feature " + z->name, path);
    }
}

}  // namespace

void writeZones(const ZoneSet& zones, const std::filesystem::path& gpkgPath) {
    namespace fs = std::filesystem;
    const fs::path tmp = gpkgPath.parent_path() /
                         (gpkgPath.stem().string() + ".partial" + gpkgPath.extension().string());
    fs::remove(tmp);
    try {
        {
            gdal::DatasetPtr ds = gdal::createVector("GPKG", tmp.string());
            std::optional<OGRSpatialReference> srs;
            if (!zones.crs.empty()) srs = gdal::spatialRef(zones.crs.wkt());
            for (GeometryKind kind : {GeometryKind::Polygon, GeometryKind::Line, GeometryKind::Point}) {
                std::vector<const Zone*> zs;
                for (const Zone& z : zones.zones)
                    if (z.kind == kind) zs.push_back(&z);
                if (!zs.empty()) writeLayer(*ds, zs, kind, srs ? &*srs : nullptr, gpkgPath.string());
            }
        }  // closes (and flushes) the GeoPackage before it gets its final name
        fs::rename(tmp, gpkgPath);
    } catch (...) {
        std::error_code ec;
        fs::remove(tmp, ec);
        throw;
    }
}

ZoneSet readRunZones(const std::filesystem::path& terrainDir, const Heightfield& dem, const std::string& stage) {
    const std::filesystem::path file = terrainDir / "zones.gpkg";
    if (!std::filesystem::is_regular_file(file))
        throw InputError(fmt::format("{}: not found: build-terrain made the terrain only (no terrain.zones); {} needs "
                                     "a source, a sediment zone and a monitor: set terrain.zones and run `pipeline "
                                     "build-terrain` again",
                                     file.string(), stage));
    ZoneSet zones = readZones(file, dem.crs());
    validateZones(zones, dem);
    return zones;
}

}  // namespace sabo
