#pragma once
// A fixed rigid triangle surface (MAT_RIGID shells) binned on a uniform grid for fast
// closest-point queries within a fixed radius. Each triangle is listed in every bin its
// bounding box, grown by the query radius, overlaps, so a query reads only its own bin.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <utility>
#include <string>
#include <vector>

#include "solver/walls/TriangleSurface.hpp"

namespace sabo::solver {

// Nearest feature of one part of a surface to a query point.
// The sign of `distance` uses the pseudo-normal of the closest feature (face, edge or
// vertex), which classifies points correctly even where the closest point is an edge.
// On a surface whose rim is the model's edge (TriangleSurface::rimIsModelEdge, a terrain),
// a point whose closest feature lies on that rim (an edge of a single triangle, or a node
// on one) is beyond the surface and never counts as behind.
struct SurfaceHit {
    int triangle = -1;
    int part = -1;
    double distance = 0.0;  // signed: < 0 if the point is behind a face (penetrated)
    Vec3 normal = Vec3::Zero();  // unit, from the surface towards the particle side
};

class RigidSurface {
public:
    // queryRadius > 0: the largest radius forEachPartHit will be asked for.
    RigidSurface(TriangleSurface surface, double queryRadius, const std::string& where = "rigid surface");

    const TriangleSurface& mesh() const { return mesh_; }
    int partCount() const { return static_cast<int>(mesh_.partNames.size()); }
    double triangleArea(int t) const { return area_[t]; }
    double triangleMaxEdge(int t) const { return maxEdge_[t]; }
    // A / l_max of triangle t (the penalty stiffness alpha K A / l_max scales with it), and the
    // largest of the surface's, m.
    double segment(int t) const { return area_[t] / maxEdge_[t]; }
    double maxSegment() const { return maxSegment_; }

    // For each part with a triangle within |distance| < radius of p, calls f(hit) once with
    // that part's closest triangle (ties: lowest triangle index). radius <= queryRadius.
    template <class F>
    void forEachPartHit(const Vec3& p, double radius, F&& f) const {
        const std::int64_t bin = binOf(p);
        if (bin < 0) return;
        forEachPartHitAmong(p, radius, binTris_.data() + binStart_[bin], binTris_.data() + binStart_[bin + 1], f);
    }

    // Writes to out[0 .. capacity) the triangles (ascending) that may be their part's hit
    // (its nearest within `radius`) at some point within `skin` of p, and returns how many
    // there are (> capacity: the list overflowed). radius + skin <= queryRadius. A particle
    // that has moved less than `skin` since can ask forEachPartHitAmong over this list
    // instead of its bin (a few triangles about the nearest point, not all near the bin),
    // with the same result.
    std::uint32_t candidatesNear(const Vec3& p, double radius, double skin, std::uint32_t* out,
                                 std::uint32_t capacity) const;

    // forEachPartHit over the triangles [first, last) (ascending index), which must hold
    // every triangle within radius of p: a bin's list, or candidatesNear's.
    // The exact closest point is the cost, so a cheap lower bound on each triangle's
    // distance (lowerBound2) skips those out of reach, and the triangle with the lowest
    // bound is taken first: on a terrain it usually wins, and the
    // others' bounds then exceed the part's best. The margins keep round-off from skipping
    // a tie, so each part's hit equals the brute force, and hits are reported in part
    // order: the result depends on p alone, not on the list or its order.
    template <class F>
    void forEachPartHitAmong(const Vec3& p, double radius, const std::uint32_t* first, const std::uint32_t* last,
                             F&& f) const {
        constexpr int maxParts = 8, batch = 64;
        SurfaceHit best[maxParts];
        double beaten2[maxParts];  // reach2(|best distance|): a bound above it cannot win
        int count = 0;
        const double inReach2 = reach2(radius);
        auto consider = [&](int t, double lower2) {
            const int part = bound_[t].part;
            int slot = 0;
            while (slot < count && best[slot].part != part) ++slot;
            if (slot < count && lower2 > beaten2[slot]) return;
            SurfaceHit h;
            if (!hitTriangle(p, t, radius, h)) return;
            if (slot == count) {
                if (count == maxParts) return;  // more parts within one radius than we track
                ++count;
            } else if (!(std::abs(h.distance) < std::abs(best[slot].distance) ||
                         (std::abs(h.distance) == std::abs(best[slot].distance) && h.triangle < best[slot].triangle))) {
                return;
            }
            best[slot] = h;
            beaten2[slot] = reach2(std::abs(h.distance));
        };
        double bound2[batch], lower2[batch];
        int inReach[batch];
        for (const std::uint32_t* k = first; k != last;) {
            const int take = int(std::min<std::ptrdiff_t>(batch, last - k));
            lowerBounds2(p, k, take, bound2);
            int m = 0, nearest = 0;
            for (int a = 0; a < take; ++a) {
                const double l2 = bound2[a];
                if (!(l2 < inReach2)) continue;
                if (m == 0 || l2 < lower2[nearest]) nearest = m;
                lower2[m] = l2;
                inReach[m++] = int(k[a]);
            }
            k += take;
            if (m == 0) continue;
            consider(inReach[nearest], lower2[nearest]);
            for (int a = 0; a < m; ++a)
                if (a != nearest) consider(inReach[a], lower2[a]);
        }
        for (int a = 1; a < count; ++a)
            for (int b = a; b > 0 && best[b].part < best[b - 1].part; --b) std::swap(best[b], best[b - 1]);
        for (int s = 0; s < count; ++s) f(best[s]);
    }

    // Brute-force reference (all triangles), same result contract; for tests.
    SurfaceHit closestBruteForce(const Vec3& p, int part) const;

private:
    std::int64_t binOf(const Vec3& p) const;
    // Squared lower bound on the distance from p to triangle t: the distance to the disc of
    // radius `reach` about its centroid in its plane, which holds the triangle. Tighter than
    // the plane or the bounding sphere alone: on a terrain it tells the triangle under p
    // from its coplanar neighbours.
    double lowerBound2(const Vec3& p, int t) const;
    // lowerBound2 of the n triangles t[0 .. n) to out, 8 at a time (the query's hot loop).
    // Vectorised, its rounding may differ from the scalar call's in the last bit: the
    // margins of reach2 cover that.
    void lowerBounds2(const Vec3& p, const std::uint32_t* t, int n, double* out) const;
    // The squared reach that keeps round-off from skipping a triangle at distance d.
    static double reach2(double d) {
        const double r = d * (1.0 + 1e-9) + 1e-12;
        return r * r;
    }
    void buildPseudoNormals();
    bool hitTriangle(const Vec3& p, int t, double radius, SurfaceHit& out) const;

    TriangleSurface mesh_;
    struct Bound {          // what the query's cheap rejection reads, one cache line per triangle
        Vec3 normal;        // unit face normal (also the pseudo-normal of the face)
        double offset;      // normal . (a vertex): the plane is normal . x = offset
        Vec3 centre;        // centroid
        float reach;        // largest centroid-vertex distance, rounded up
        std::int32_t part;
    };
    std::vector<Bound> bound_;
    // lowerBound2 from the triangle's bound, in scalars so that lowerBounds2's loop vectorises.
    static double lowerBound2(const Bound& b, double px, double py, double pz) {
        const double h = b.normal.x() * px + b.normal.y() * py + b.normal.z() * pz - b.offset;
        const double qx = px - b.centre.x(), qy = py - b.centre.y(), qz = pz - b.centre.z();
        const double inPlane = std::sqrt(std::max(qx * qx + qy * qy + qz * qz - h * h, 0.0));
        const double beyond = std::max(inPlane - double(b.reach), 0.0);
        return h * h + beyond * beyond;
    }
    struct Corners {  // the vertices, copied: the exact query reads them without two indirections
        Vec3 a, b, c;
    };
    std::vector<Corners> corner_;
    std::vector<Vec3> edgeNormal_;    // 3 per triangle (ab, bc, ca): sum of adjacent face normals
    std::vector<Vec3> vertexNormal_;  // per node: angle-weighted sum of incident face normals
    // 3 per triangle / per node: on an edge of one triangle (all 0 unless rimIsModelEdge)
    std::vector<std::uint8_t> edgeOnRim_, nodeOnRim_;
    std::vector<double> area_, maxEdge_;
    double maxSegment_ = 0.0;
    Vec3 origin_;
    double bin_ = 1.0, radius_ = 0.0;
    int nx_ = 1, ny_ = 1, nz_ = 1;
    std::vector<std::uint32_t> binStart_, binTris_;
};

inline double RigidSurface::lowerBound2(const Vec3& p, int t) const {
    return lowerBound2(bound_[t], p.x(), p.y(), p.z());
}

}  // namespace sabo::solver
