#pragma once
// The plain triangle shells the solver consumes (terrain, check dam,
// buildings): nodes, triangles, and a named part per triangle. No gmsh types;
// writeMsh/readMsh convert to and from MSH 4.1 files through gmsh.
#include <array>
#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

namespace sabo::mesh {

struct SurfaceMesh {
    std::vector<std::array<double, 3>> nodes;  // m, in the terrain CRS
    std::vector<std::array<int, 3>> triangles;  // indices into nodes, counter-clockwise seen
                                                 // from outside (terrain: from above)
    std::vector<int> trianglePart;              // index into partNames, one per triangle
    std::vector<std::string> partNames;

    int partIndex(const std::string& name) const;  // -1 if absent
    // Appends a part and returns its index; throws std::invalid_argument if the
    // name is empty or already used.
    int addPart(const std::string& name);

    // Per-part measures; part must be a valid index.
    std::size_t triangleCount(int part) const;
    double area(int part) const;       // 3D surface area (m2)
    // Sum of the triangles' areas projected on the xy plane, unsigned (m2). For a
    // surface that is a graph over xy (the terrain) this is its plan-view area.
    double planArea(int part) const;
    // Closed and consistently oriented: every edge is used by exactly two
    // triangles of the part, once in each direction.
    bool isClosed(int part) const;
    // Divergence theorem, sum of a.(b x c)/6 (m3); positive for a closed part
    // with outward normals.
    double enclosedVolume(int part) const;

    // Unit normal of triangle t (right-hand rule on its node order).
    std::array<double, 3> normal(std::size_t t) const;
    // Appends all parts of `other`; throws std::invalid_argument on a clash of part names.
    void append(const SurfaceMesh& other);
    // A mesh of this one's part `part` alone (same name), with only the nodes it uses,
    // renumbered in order of first use.
    SurfaceMesh extractPart(int part) const;
};

// MSH 4.1 through gmsh (Mesh.MshFileVersion 4.1): one discrete surface per
// part carrying its 3-node triangles, a physical surface named after the part,
// and for closed parts also a discrete volume bounded by it with a physical
// volume of the same name. Node tag = node index + 1, element tags in triangle
// order. Only nodes used by some triangle are written. The file is written
// under a temporary name in the same folder and renamed at the end.
void writeMsh(const SurfaceMesh& mesh, const std::filesystem::path& path);
// 3-node triangles of every physical surface become parts named after it
// (surface entities outside any physical group become parts "surface_<tag>").
// Nodes are renumbered densely in increasing tag order, so a file written by
// writeMsh reads back with identical node and triangle order.
// Throws sabo::InputError if the file is missing or unreadable.
SurfaceMesh readMsh(const std::filesystem::path& path);

}  // namespace sabo::mesh
