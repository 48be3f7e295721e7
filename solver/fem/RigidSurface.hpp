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
            SurfaceHit h;
            if (!hitTriangle(p, static_cast<int>(binTris_[k]), radius, h)) continue;
            int slot = 0;
            while (slot < count && best[slot].part != h.part) ++slot;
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
    std::vector<Vec3> faceNormal_;
    std::vector<Vec3> edgeNormal_;    // 3 per triangle (ab, bc, ca): sum of adjacent face normals
    std::vector<Vec3> vertexNormal_;  // per node: angle-weighted sum of incident face normals
    std::vector<double> area_, maxEdge_;
    Vec3 origin_;
    double bin_ = 1.0, radius_ = 0.0;
    int nx_ = 1, ny_ = 1, nz_ = 1;
    std::vector<std::uint32_t> binStart_, binTris_;
};

}  // namespace sabo::solver
