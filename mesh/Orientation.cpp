#include "mesh/Orientation.hpp"

#include <algorithm>
#include <cstdint>
#include <unordered_map>
#include <utility>

namespace sabo::mesh {

bool orientOutward(SurfaceMesh& mesh, int part) {
    std::vector<std::size_t> tris;
    for (std::size_t t = 0; t < mesh.triangles.size(); ++t)
        if (mesh.trianglePart[t] == part) tris.push_back(t);
    if (tris.empty()) return false;

    // Undirected edge -> the (at most two) local triangles using it.
    auto key = [](int a, int b) {
        if (a > b) std::swap(a, b);
        return (static_cast<std::uint64_t>(a) << 32) | static_cast<std::uint32_t>(b);
    };
    std::unordered_map<std::uint64_t, std::vector<int>> edgeTris;
    for (std::size_t l = 0; l < tris.size(); ++l) {
        const auto& t = mesh.triangles[tris[l]];
        for (int e = 0; e < 3; ++e) edgeTris[key(t[e], t[(e + 1) % 3])].push_back(static_cast<int>(l));
    }
    for (const auto& [k, v] : edgeTris)
        if (v.size() != 2) return false;

    auto hasDirected = [&](std::size_t l, int a, int b) {
        const auto& t = mesh.triangles[tris[l]];
        for (int e = 0; e < 3; ++e)
            if (t[e] == a && t[(e + 1) % 3] == b) return true;
        return false;
    };
    std::vector<int> component(tris.size(), -1);
    int components = 0;
    for (std::size_t seed = 0; seed < tris.size(); ++seed) {
        if (component[seed] >= 0) continue;
        const int c = components++;
        std::vector<std::size_t> stack{seed}, members;
        component[seed] = c;
        while (!stack.empty()) {  // flood fill, flipping neighbours to agree
            const std::size_t l = stack.back();
            stack.pop_back();
            members.push_back(l);
            const auto t = mesh.triangles[tris[l]];
            for (int e = 0; e < 3; ++e) {
                const int a = t[e], b = t[(e + 1) % 3];
                const auto& pair = edgeTris[key(a, b)];
                const std::size_t other = static_cast<std::size_t>(pair[0] == static_cast<int>(l) ? pair[1] : pair[0]);
                const bool agrees = hasDirected(other, b, a);
                if (component[other] < 0) {
                    if (!agrees) std::swap(mesh.triangles[tris[other]][1], mesh.triangles[tris[other]][2]);
                    component[other] = c;
                    stack.push_back(other);
                } else if (!agrees) {
                    return false;  // not orientable (a Moebius-like surface)
                }
            }
        }
        // Divergence theorem on this component alone, relative to one of its nodes.
        const auto& o = mesh.nodes[mesh.triangles[tris[members.front()]][0]];
        double volume = 0;
        for (std::size_t l : members) {
            const auto& t = mesh.triangles[tris[l]];
            double p[3][3];
            for (int v = 0; v < 3; ++v)
                for (int d = 0; d < 3; ++d) p[v][d] = mesh.nodes[t[v]][d] - o[d];
            volume += p[0][0] * (p[1][1] * p[2][2] - p[1][2] * p[2][1]) -
                      p[0][1] * (p[1][0] * p[2][2] - p[1][2] * p[2][0]) +
                      p[0][2] * (p[1][0] * p[2][1] - p[1][1] * p[2][0]);
        }
        if (volume < 0)
            for (std::size_t l : members) std::swap(mesh.triangles[tris[l]][1], mesh.triangles[tris[l]][2]);
    }
    return true;
}

}  // namespace sabo::mesh
