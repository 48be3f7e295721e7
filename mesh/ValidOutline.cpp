#include "mesh/ValidOutline.hpp"

#include <cmath>
#include <cstdint>
#include <stdexcept>

namespace sabo::mesh {
namespace {

// Lattice directions in counter-clockwise order, so a left turn is (d + 1) % 4.
constexpr int kDx[4] = {1, 0, -1, 0};  // E, N, W, S
constexpr int kDy[4] = {0, 1, 0, -1};

struct P2i {
    std::int64_t x, y;  // doubled lattice coordinates: cell-edge midpoints are integers
};

// Drops points where the ring goes straight on (exact integer test).
std::vector<P2i> mergeCollinear(const std::vector<P2i>& pts) {
    auto straight = [](P2i a, P2i b, P2i c) {
        const std::int64_t ux = b.x - a.x, uy = b.y - a.y, vx = c.x - b.x, vy = c.y - b.y;
        return ux * vy - uy * vx == 0 && ux * vx + uy * vy > 0;
    };
    std::vector<P2i> r;
    for (const P2i& p : pts) {
        while (r.size() >= 2 && straight(r[r.size() - 2], r.back(), p)) r.pop_back();
        r.push_back(p);
    }
    std::size_t front = 0;  // close the ring: test the seam in both directions
    bool changed = true;
    while (changed && r.size() - front >= 3) {
        changed = false;
        if (straight(r[r.size() - 2], r.back(), r[front])) r.pop_back(), changed = true;
        else if (straight(r.back(), r[front], r[front + 1])) ++front, changed = true;
    }
    return {r.begin() + static_cast<std::ptrdiff_t>(front), r.end()};
}

class CellMask {
public:
    explicit CellMask(const Heightfield& dem) : dem_(dem) {}
    // Column i from the west, row k from the south.
    bool valid(int i, int k) const {
        return i >= 0 && k >= 0 && i < dem_.nx() && k < dem_.ny() && dem_.valid(i, dem_.ny() - 1 - k);
    }

private:
    const Heightfield& dem_;
};

}  // namespace

std::vector<OutlinePolygon> validOutline(const Heightfield& dem) {
    const int nx = dem.nx(), ny = dem.ny();
    const CellMask cells(dem);
    const std::size_t stride = static_cast<std::size_t>(nx) + 1;
    auto vid = [&](int I, int K) { return static_cast<std::size_t>(K) * stride + I; };

    // Directed boundary edges with the valid cell on their left, as bit masks of
    // outgoing directions per lattice vertex.
    std::vector<std::uint8_t> out(stride * (static_cast<std::size_t>(ny) + 1), 0);
    for (int k = 0; k < ny; ++k)
        for (int i = 0; i < nx; ++i) {
            if (!cells.valid(i, k)) continue;
            if (!cells.valid(i, k - 1)) out[vid(i, k)] |= 1;          // bottom, east
            if (!cells.valid(i + 1, k)) out[vid(i + 1, k)] |= 2;      // right, north
            if (!cells.valid(i, k + 1)) out[vid(i + 1, k + 1)] |= 4;  // top, west
            if (!cells.valid(i - 1, k)) out[vid(i, k + 1)] |= 8;      // left, south
        }
    const std::vector<std::uint8_t> all = out;

    std::vector<Ring> outers, holes;
    const double h = 0.5 * dem.cell();
    const double x0 = dem.grid().xmin, y0 = dem.grid().ymin();
    for (int K = 0; K <= ny; ++K)
        for (int I = 0; I <= nx; ++I) {
            while (out[vid(I, K)]) {
                int d = 0;
                while (!(out[vid(I, K)] & (1 << d))) ++d;
                const int sI = I, sK = K, sd = d;
                int cI = I, cK = K;
                std::vector<P2i> mids;
                while (true) {
                    out[vid(cI, cK)] &= static_cast<std::uint8_t>(~(1 << d));
                    mids.push_back({2 * cI + kDx[d], 2 * cK + kDy[d]});
                    cI += kDx[d];
                    cK += kDy[d];
                    // Two ways on only where valid cells touch at a corner: turning
                    // left stays around the same cell (4-connectivity).
                    const std::uint8_t m = all[vid(cI, cK)];
                    int nd = (d + 1) % 4;
                    if (!(m & (1 << nd))) {
                        nd = 0;
                        while (nd < 4 && !(m & (1 << nd))) ++nd;
                        if (nd == 4) throw std::logic_error("validOutline: open boundary chain");
                    }
                    if (cI == sI && cK == sK && nd == sd) break;
                    d = nd;
                }
                Ring ring;
                for (const P2i& p : mergeCollinear(mids)) ring.push_back({x0 + p.x * h, y0 + p.y * h});
                (signedArea(ring) > 0 ? outers : holes).push_back(std::move(ring));
            }
        }

    std::vector<OutlinePolygon> polys(outers.size());
    std::vector<double> areas(outers.size());
    std::vector<BoundingBox> boxes(outers.size());
    for (std::size_t o = 0; o < outers.size(); ++o) {
        areas[o] = signedArea(outers[o]);
        for (const Vec2& p : outers[o]) boxes[o].add(p);
        polys[o].outer = std::move(outers[o]);
    }
    // A hole belongs to the smallest outer ring around it (islands in holes are outer rings).
    for (Ring& hole : holes) {
        const Vec2 p = hole.front();
        std::size_t best = polys.size();
        for (std::size_t o = 0; o < polys.size(); ++o)
            if (boxes[o].contains(p) && (best == polys.size() || areas[o] < areas[best]) &&
                insideRing(polys[o].outer, p))
                best = o;
        if (best == polys.size()) throw std::logic_error("validOutline: hole outside every outer ring");
        polys[best].holes.push_back(std::move(hole));
    }
    return polys;
}

}  // namespace sabo::mesh
