#pragma once
// A rigid wall as plain triangle arrays, the solver's only view of terrain and structures
// (the mesh module converts its .msh surfaces into this). Orientation convention: each
// triangle's normal (b - a) x (c - a) points to the side where particles live; a particle
// found behind a face is pushed back out along it.
#include <array>
#include <string>
#include <vector>

#include "solver/core/Vec3.hpp"

namespace sabo::solver {

struct TriangleSurface {
    std::vector<Vec3> nodes;                    // m
    std::vector<std::array<int, 3>> triangles;  // node indices
    std::vector<int> part;                      // part index per triangle, into partNames
    std::vector<std::string> partNames;         // e.g. "terrain", "dam"
    // Spin: a surface of revolution turning about its own axis (a rotating drum and its end
    // discs, docs/validation.md V6) keeps its shape, so the mesh stays put and only the contacts
    // see the wall velocity spinOmega x (x - spinCenter). Zero: a fixed wall. Any other
    // surface given a spin would move without its mesh following.
    Vec3 spinCenter = Vec3::Zero();  // m, a point on the axis
    Vec3 spinOmega = Vec3::Zero();   // rad/s, along the axis
    Vec3 velocityAt(const Vec3& x) const { return spinOmega.cross(x - spinCenter); }
    bool spinning() const { return spinOmega.squaredNorm() > 0.0; }
    // The open rim (edges of one triangle) is the edge of the model, as a terrain mesh's
    // boundary is: beyond it there is no inside, and a point there is never behind the
    // surface (RigidSurface.hpp). False (a container's wall tops): such a point counts as
    // behind by the pseudo-normal test, as everywhere else.
    bool rimIsModelEdge = false;

    // Throws sabo::InputError naming `where`, the triangle and the bad index or shape.
    void validate(const std::string& where) const;
};

// Axis-aligned box walls open at the top (floor, x-, x+, y-, y+ as five parts named
// "<prefix>floor", ...), normals pointing inwards. For 2D runs (x-z plane) pass dim = 2:
// the y walls are omitted and the others span y in [lo.y, hi.y] (choose it around 0).
TriangleSurface openBox(const Vec3& lo, const Vec3& hi, int dim, const std::string& prefix = "");

// A closed axis-aligned block (an obstacle, a dam) as one part `name`, normals pointing
// outwards (particles live outside).
TriangleSurface solidBox(const Vec3& lo, const Vec3& hi, const std::string& name);

}  // namespace sabo::solver
