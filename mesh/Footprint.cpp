#include "mesh/Footprint.hpp"

#include <cmath>
#include <stdexcept>

namespace sabo::mesh {
namespace {

// Sign of the orientation of (a, b, c): +1 counter-clockwise, -1 clockwise, 0 collinear.
int orient(Vec2 a, Vec2 b, Vec2 c, double eps) {
    const double v = cross(b - a, c - a);
    return v > eps ? 1 : (v < -eps ? -1 : 0);
}

bool onSegment(Vec2 p, Vec2 a, Vec2 b, double eps) {
    return std::min(a.x, b.x) - eps <= p.x && p.x <= std::max(a.x, b.x) + eps &&
           std::min(a.y, b.y) - eps <= p.y && p.y <= std::max(a.y, b.y) + eps;
}

// Closed segments ab and cd share a point.
bool segmentsTouch(Vec2 a, Vec2 b, Vec2 c, Vec2 d, double eps) {
    const int o1 = orient(a, b, c, eps), o2 = orient(a, b, d, eps);
    const int o3 = orient(c, d, a, eps), o4 = orient(c, d, b, eps);
    if (o1 * o2 < 0 && o3 * o4 < 0) return true;
    return (o1 == 0 && onSegment(c, a, b, eps)) || (o2 == 0 && onSegment(d, a, b, eps)) ||
           (o3 == 0 && onSegment(a, c, d, eps)) || (o4 == 0 && onSegment(b, c, d, eps));
}

}  // namespace

Ring dropRepeatedVertices(const Ring& ring, double tolerance) {
    Ring r;
    for (const Vec2& p : ring)
        if (r.empty() || norm(p - r.back()) > tolerance) r.push_back(p);
    while (r.size() > 1 && norm(r.front() - r.back()) <= tolerance) r.pop_back();
    return r;
}

bool ringIsSimple(const Ring& ring) {
    const std::size_t n = ring.size();
    if (n < 3) return false;
    BoundingBox box;
    for (const Vec2& p : ring) box.add(p);
    const double scale = std::max(box.width(), box.height());
    const double eps = 1e-12 * scale * scale;  // for cross products (length^2)
    for (std::size_t i = 0; i < n; ++i) {
        const Vec2 a = ring[i], b = ring[(i + 1) % n];
        for (std::size_t j = i + 1; j < n; ++j) {
            const Vec2 c = ring[j], d = ring[(j + 1) % n];
            const bool adjacent = j == i + 1 || (i == 0 && j == n - 1);
            if (!adjacent) {
                if (segmentsTouch(a, b, c, d, eps)) return false;
            } else {
                // Adjacent edges share one vertex; they must not fold back onto each other.
                const Vec2 shared = j == i + 1 ? b : a;
                const Vec2 p = j == i + 1 ? a : b, q = j == i + 1 ? d : c;
                if (orient(p, shared, q, eps) == 0 && dot(p - shared, q - shared) > 0) return false;
            }
        }
    }
    return true;
}

Ring wallFootprint(const std::vector<Vec2>& crestLine, double thickness) {
    if (!(thickness > 0)) throw std::invalid_argument("thickness must be > 0");
    std::vector<Vec2> line;
    for (const Vec2& p : crestLine)
        if (line.empty() || norm(p - line.back()) > 1e-9 * std::max(1.0, thickness)) line.push_back(p);
    if (line.size() < 2) throw std::invalid_argument("the crest line needs two distinct points");

    const double h = 0.5 * thickness;
    const std::size_t n = line.size();
    std::vector<Vec2> normals;  // left unit normal of each segment
    for (std::size_t i = 0; i + 1 < n; ++i) {
        const Vec2 d = line[i + 1] - line[i];
        normals.push_back((1.0 / norm(d)) * Vec2{-d.y, d.x});
    }
    // Offset of vertex i: h times the mitre vector (n_a + n_b) / (1 + n_a.n_b),
    // which lies on both offset lines.
    std::vector<Vec2> offset(n);
    offset[0] = h * normals.front();
    offset[n - 1] = h * normals.back();
    for (std::size_t i = 1; i + 1 < n; ++i) {
        const Vec2 a = normals[i - 1], b = normals[i];
        const double c = dot(a, b);  // cosine of the turn angle
        if (c < -0.5) throw std::invalid_argument("the crest line turns by more than 120 degrees at a vertex");
        offset[i] = (h / (1 + c)) * (a + b);
    }
    Ring ring;  // right side forwards, then left side backwards: counter-clockwise
    for (std::size_t i = 0; i < n; ++i) ring.push_back(line[i] - offset[i]);
    for (std::size_t i = n; i-- > 0;) ring.push_back(line[i] + offset[i]);
    if (!ringIsSimple(ring))
        throw std::invalid_argument("the buffered crest line crosses itself (segments too short for the thickness)");
    return ring;
}

}  // namespace sabo::mesh
