#include "mesh/TerrainClip.hpp"

#include "mesh/ValidOutline.hpp"

#include <ogr_geometry.h>

#include <algorithm>
#include <memory>
#include <stdexcept>

namespace sabo::mesh {

namespace {

std::unique_ptr<OGRLinearRing> toOgrRing(const Ring& ring) {
    auto r = std::make_unique<OGRLinearRing>();
    for (Vec2 p : ring) r->addPoint(p.x, p.y);
    r->closeRings();
    return r;
}

std::unique_ptr<OGRPolygon> toOgrPolygon(const Ring& outer, const std::vector<Ring>& holes = {}) {
    auto poly = std::make_unique<OGRPolygon>();
    poly->addRingDirectly(toOgrRing(outer).release());
    for (const Ring& h : holes) poly->addRingDirectly(toOgrRing(h).release());
    return poly;
}

Ring fromOgrRing(const OGRLinearRing& r) {
    Ring out;
    for (int i = 0; i + 1 < r.getNumPoints(); ++i) out.push_back({r.getX(i), r.getY(i)});
    if (signedArea(out) < 0) std::reverse(out.begin(), out.end());
    return out;
}

}  // namespace

std::optional<ClippedFootprint> clipToValidArea(const Ring& footprint, const Heightfield& dem) {
    OGRMultiPolygon valid;
    for (const OutlinePolygon& p : validOutline(dem)) valid.addGeometryDirectly(toOgrPolygon(p.outer, p.holes).release());
    std::unique_ptr<OGRGeometry> inset(valid.Buffer(-0.5 * dem.cell()));
    const auto shape = toOgrPolygon(openRing(footprint));
    if (!inset) throw std::runtime_error("clipToValidArea: OGR Buffer failed (is GDAL built with GEOS?)");
    std::unique_ptr<OGRGeometry> cut(shape->Intersection(inset.get()));
    if (!cut) throw std::runtime_error("clipToValidArea: OGR Intersection failed");

    // The pieces of the cut, largest first.
    const OGRPolygon* best = nullptr;
    int pieces = 0;
    auto consider = [&](const OGRGeometry* g) {
        if (wkbFlatten(g->getGeometryType()) != wkbPolygon) return;
        const auto* poly = g->toPolygon();
        if (poly->IsEmpty() || poly->get_Area() <= 0) return;
        ++pieces;
        if (!best || poly->get_Area() > best->get_Area()) best = poly;
    };
    if (const auto* coll = dynamic_cast<const OGRGeometryCollection*>(cut.get()))
        for (const OGRGeometry* g : *coll) consider(g);
    else
        consider(cut.get());
    if (!best) return std::nullopt;

    ClippedFootprint out;
    // The solids are extruded from outer rings only: a piece around a nodata hole keeps
    // its outer ring, and its area is that ring's, so the figures describe the solid.
    out.ring = fromOgrRing(*best->getExteriorRing());
    out.keptArea = signedArea(out.ring);
    out.lostArea = shape->get_Area() - out.keptArea;
    out.pieces = pieces;
    return out;
}

}  // namespace sabo::mesh
