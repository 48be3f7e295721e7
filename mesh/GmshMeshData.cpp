#include "mesh/GmshMeshData.hpp"

#include <gmsh.h>

#include <algorithm>
#include <cstdint>
#include <numeric>
#include <stdexcept>

namespace sabo::mesh {

SurfaceMesh extractTriangles(const std::vector<int>& surfaceTags) {
    constexpr int kTriangle3 = 2;  // MSH element type of the 3-node triangle
    std::vector<std::size_t> elemTags, elemNodes;
    if (surfaceTags.empty()) {
        gmsh::model::mesh::getElementsByType(kTriangle3, elemTags, elemNodes, -1);
    } else {
        for (int s : surfaceTags) {
            std::vector<std::size_t> et, en;
            gmsh::model::mesh::getElementsByType(kTriangle3, et, en, s);
            elemTags.insert(elemTags.end(), et.begin(), et.end());
            elemNodes.insert(elemNodes.end(), en.begin(), en.end());
        }
    }
    return assembleTriangles(elemTags, elemNodes);
}

SurfaceMesh assembleTriangles(const std::vector<std::size_t>& elemTags, const std::vector<std::size_t>& elemNodes,
                              const std::vector<int>& parts) {
    if (elemNodes.size() != 3 * elemTags.size() || (!parts.empty() && parts.size() != elemTags.size()))
        throw std::invalid_argument("assembleTriangles: inconsistent array sizes");
    std::vector<std::size_t> nodeTags;
    std::vector<double> coord, param;
    gmsh::model::mesh::getNodes(nodeTags, coord, param, -1, -1, false, false);

    // Dense renumbering of the used nodes in increasing tag order.
    std::size_t maxTag = 0;
    for (std::size_t t : nodeTags) maxTag = std::max(maxTag, t);
    std::vector<std::size_t> slot(maxTag + 1, SIZE_MAX);  // tag -> position in coord
    for (std::size_t k = 0; k < nodeTags.size(); ++k) slot[nodeTags[k]] = k;
    std::vector<char> used(maxTag + 1, 0);
    for (std::size_t t : elemNodes) {
        if (t > maxTag || slot[t] == SIZE_MAX) throw std::runtime_error("gmsh mesh: triangle uses an unknown node");
        used[t] = 1;
    }
    SurfaceMesh mesh;
    std::vector<int> index(maxTag + 1, -1);
    for (std::size_t t = 0; t <= maxTag; ++t)
        if (used[t]) {
            index[t] = static_cast<int>(mesh.nodes.size());
            const std::size_t k = slot[t];
            mesh.nodes.push_back({coord[3 * k], coord[3 * k + 1], coord[3 * k + 2]});
        }

    std::vector<std::size_t> order(elemTags.size());
    std::iota(order.begin(), order.end(), 0);
    std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return elemTags[a] < elemTags[b]; });
    mesh.triangles.reserve(order.size());
    for (std::size_t e : order) {
        mesh.triangles.push_back({index[elemNodes[3 * e]], index[elemNodes[3 * e + 1]], index[elemNodes[3 * e + 2]]});
        if (!parts.empty()) mesh.trianglePart.push_back(parts[e]);
    }
    return mesh;
}

}  // namespace sabo::mesh
