#pragma once
// A fixed rigid triangle surface (MAT_RIGID shells) binned on a uniform grid for fast
// closest-point queries within a fixed radius. Each triangle is listed in every bin its
// bounding box, grown by the query radius, overlaps, so a query reads only its own bin.
#include <cstdint>
#include <string>
#include <vector>

#include "solver/fem/TriangleSurface.hpp"

namespace sabo::solver {

// Nearest feature of one part of a surface to a query point.
// The sign of `distance` uses the pseudo-normal of the closest feature (face, edge or
// vertex), which classifies points correctly even where the closest point is an edge.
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

    // For each part with a triangle within |distance| < radius of p, calls f(hit) once with
    // that part's closest triangle (ties: lowest triangle index). radius <= queryRadius.
    template <class F>
    void forEachPartHit(const Vec3& p, double radius, F&& f) const {
        constexpr int maxParts = 8;
        SurfaceHit best[maxParts];
        int count = 0;
        const std::int64_t bin = binOf(p);
        if (bin < 0) return;
        for (std::uint32_t k = binStart_[bin]; k < binStart_[bin + 1]; ++k) {
            // A lower bound on the distance (to the triangle's plane, and to its bounding
            // sphere) skips the exact closest point for triangles that are out of reach or
            // farther than the part's best so far: most of the bin on a terrain. The margin
            // keeps round-off from skipping a tie, so the result equals the brute force.
            const int t = static_cast<int>(binTris_[k]);
            const Bound& b = bound_[t];
            const double lower = std::max(std::abs(b.normal.dot(p) - b.offset), (p - b.centre).norm() - b.reach);
            if (!(lower < radius * (1.0 + 1e-9) + 1e-12)) continue;
            int slot = 0;
            while (slot < count && best[slot].part != b.part) ++slot;
            if (slot < count && lower > std::abs(best[slot].distance) * (1.0 + 1e-9) + 1e-12) continue;
            SurfaceHit h;
            if (!hitTriangle(p, t, radius, h)) continue;
            if (slot == count) {
                if (count == maxParts) continue;  // more parts within one radius than we track
                best[count++] = h;
            } else if (std::abs(h.distance) < std::abs(best[slot].distance) ||
                       (std::abs(h.distance) == std::abs(best[slot].distance) && h.triangle < best[slot].triangle)) {
                best[slot] = h;
            }
        }
        for (int s = 0; s < count; ++s) f(best[s]);
    }

    // Brute-force reference (all triangles), same result contract; for tests.
    SurfaceHit closestBruteForce(const Vec3& p, int part) const;

private:
    std::int64_t binOf(const Vec3& p) const;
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
    std::vector<Vec3> edgeNormal_;    // 3 per triangle (ab, bc, ca): sum of adjacent face normals
    std::vector<Vec3> vertexNormal_;  // per node: angle-weighted sum of incident face normals
    std::vector<double> area_, maxEdge_;
    Vec3 origin_;
    double bin_ = 1.0, radius_ = 0.0;
    int nx_ = 1, ny_ = 1, nz_ = 1;
    std::vector<std::uint32_t> binStart_, binTris_;
};

}  // namespace sabo::solver
