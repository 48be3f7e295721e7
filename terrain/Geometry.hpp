#pragma once
// Plain 2D geometry used by zones, meshing and analysis: no library types.
#include <algorithm>
#include <cmath>
#include <vector>

namespace sabo {

struct Vec2 {
    double x = 0, y = 0;
};
inline Vec2 operator+(Vec2 a, Vec2 b) { return {a.x + b.x, a.y + b.y}; }
inline Vec2 operator-(Vec2 a, Vec2 b) { return {a.x - b.x, a.y - b.y}; }
inline Vec2 operator*(double s, Vec2 a) { return {s * a.x, s * a.y}; }
inline double dot(Vec2 a, Vec2 b) { return a.x * b.x + a.y * b.y; }
inline double cross(Vec2 a, Vec2 b) { return a.x * b.y - a.y * b.x; }
inline double norm(Vec2 a) { return std::hypot(a.x, a.y); }

using Ring = std::vector<Vec2>;  // closed implicitly: last vertex != first

struct BoundingBox {
    double xmin = INFINITY, ymin = INFINITY, xmax = -INFINITY, ymax = -INFINITY;
    void add(Vec2 p) {
        xmin = std::min(xmin, p.x); xmax = std::max(xmax, p.x);
        ymin = std::min(ymin, p.y); ymax = std::max(ymax, p.y);
    }
    bool valid() const { return xmin <= xmax && ymin <= ymax; }
    double width() const { return xmax - xmin; }
    double height() const { return ymax - ymin; }
    bool contains(Vec2 p) const { return p.x >= xmin && p.x <= xmax && p.y >= ymin && p.y <= ymax; }
};

// Signed area (counter-clockwise positive), shoelace formula.
double signedArea(const Ring& ring);
// Even-odd rule point-in-polygon against the outer ring minus holes.
bool insideRing(const Ring& ring, Vec2 p);
bool insidePolygon(const std::vector<Ring>& rings, Vec2 p);
// Length of a polyline.
double polylineLength(const std::vector<Vec2>& line);
// Points every `step` metres along a polyline (both ends included).
std::vector<Vec2> resamplePolyline(const std::vector<Vec2>& line, double step);
// Points every `step` along each edge of a polyline (closed: also the edge back to the
// start), every vertex included: corners are where a boundary leaves an area first.
std::vector<Vec2> densifyPolyline(const std::vector<Vec2>& line, bool closed, double step);
// Strips a duplicated closing vertex (GIS rings repeat the first vertex).
Ring openRing(Ring ring);

}  // namespace sabo
