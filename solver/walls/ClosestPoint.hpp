#pragma once
// Closest point on a triangle to a point, by Voronoi regions of the vertices, edges and
// face (Ericson 2005, Real-Time Collision Detection, section 5.1.5). The feature it lands
// on selects the pseudo-normal that decides inside/outside (Baerentzen & Aanaes 2005).
#include "solver/core/Vec3.hpp"

namespace sabo::solver {

enum class TriangleFeature { VertexA, VertexB, VertexC, EdgeAB, EdgeBC, EdgeCA, Face };

struct ClosestPoint {
    Vec3 point;
    TriangleFeature feature = TriangleFeature::Face;
};

ClosestPoint closestPointOnTriangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c);

}  // namespace sabo::solver
