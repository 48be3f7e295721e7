#include "terrain/Geometry.hpp"

namespace sabo {

double signedArea(const Ring& ring) {
    double a = 0;
    const std::size_t n = ring.size();
    for (std::size_t i = 0; i < n; ++i) a += cross(ring[i], ring[(i + 1) % n]);
    return 0.5 * a;
}

bool insideRing(const Ring& ring, Vec2 p) {
    bool in = false;
    const std::size_t n = ring.size();
    for (std::size_t i = 0, j = n - 1; i < n; j = i++) {
        const Vec2 a = ring[i], b = ring[j];
        if ((a.y > p.y) != (b.y > p.y) && p.x < (b.x - a.x) * (p.y - a.y) / (b.y - a.y) + a.x)
            in = !in;
    }
    return in;
}

bool insidePolygon(const std::vector<Ring>& rings, Vec2 p) {
    bool in = false;
    for (const Ring& r : rings)
        if (insideRing(r, p)) in = !in;
    return in;
}

double polylineLength(const std::vector<Vec2>& line) {
    double len = 0;
    for (std::size_t i = 1; i < line.size(); ++i) len += norm(line[i] - line[i - 1]);
    return len;
}

std::vector<Vec2> resamplePolyline(const std::vector<Vec2>& line, double step) {
    std::vector<Vec2> out;
    if (line.empty()) return out;
    out.push_back(line.front());
    double carried = 0;  // distance walked since the last emitted point
    for (std::size_t i = 1; i < line.size(); ++i) {
        const Vec2 a = line[i - 1], b = line[i];
        const double seg = norm(b - a);
        double s = step - carried;
        while (s <= seg) {
            out.push_back(a + (s / seg) * (b - a));
            s += step;
        }
        carried = seg - (s - step);
    }
    if (norm(out.back() - line.back()) > 1e-9 * std::max(1.0, step)) out.push_back(line.back());
    return out;
}

Ring openRing(Ring ring) {
    if (ring.size() > 1 && ring.front().x == ring.back().x && ring.front().y == ring.back().y)
        ring.pop_back();
    return ring;
}

std::vector<Vec2> densifyPolyline(const std::vector<Vec2>& line, bool closed, double step) {
    std::vector<Vec2> out;
    const std::size_t n = line.size();
    if (n == 1) return line;
    const std::size_t edges = closed ? n : n - 1;
    for (std::size_t i = 0; i < edges; ++i) {
        const auto seg = resamplePolyline({line[i], line[(i + 1) % n]}, step);
        out.insert(out.end(), seg.begin(), seg.end());
    }
    return out;
}

}  // namespace sabo
