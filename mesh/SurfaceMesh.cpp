#include "mesh/SurfaceMesh.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <unordered_map>

namespace sabo::mesh {
namespace {

using P3 = std::array<double, 3>;

P3 sub(const P3& a, const P3& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
P3 crossP(const P3& a, const P3& b) {
    return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}

}  // namespace

int SurfaceMesh::partIndex(const std::string& name) const {
    const auto it = std::find(partNames.begin(), partNames.end(), name);
    return it == partNames.end() ? -1 : static_cast<int>(it - partNames.begin());
}

int SurfaceMesh::addPart(const std::string& name) {
    if (name.empty()) throw std::invalid_argument("SurfaceMesh: a part needs a name");
    if (partIndex(name) >= 0) throw std::invalid_argument("SurfaceMesh: part '" + name + "' already exists");
    partNames.push_back(name);
    return static_cast<int>(partNames.size()) - 1;
}

std::size_t SurfaceMesh::triangleCount(int part) const {
    return static_cast<std::size_t>(std::count(trianglePart.begin(), trianglePart.end(), part));
}

double SurfaceMesh::area(int part) const {
    double a = 0;
    for (std::size_t t = 0; t < triangles.size(); ++t) {
        if (trianglePart[t] != part) continue;
        const auto& [i, j, k] = triangles[t];
        const P3 c = crossP(sub(nodes[j], nodes[i]), sub(nodes[k], nodes[i]));
        a += 0.5 * std::sqrt(c[0] * c[0] + c[1] * c[1] + c[2] * c[2]);
    }
    return a;
}

double SurfaceMesh::planArea(int part) const {
    double a = 0;
    for (std::size_t t = 0; t < triangles.size(); ++t) {
        if (trianglePart[t] != part) continue;
        const auto& [i, j, k] = triangles[t];
        a += 0.5 * std::abs(crossP(sub(nodes[j], nodes[i]), sub(nodes[k], nodes[i]))[2]);
    }
    return a;
}

bool SurfaceMesh::isClosed(int part) const {
    // Count directed edges; a closed, consistently oriented surface uses each
    // directed edge once and its reverse once.
    std::unordered_map<std::uint64_t, int> directed;
    auto key = [](int a, int b) { return (static_cast<std::uint64_t>(a) << 32) | static_cast<std::uint32_t>(b); };
    bool any = false;
    for (std::size_t t = 0; t < triangles.size(); ++t) {
        if (trianglePart[t] != part) continue;
        any = true;
        const auto& tri = triangles[t];
        for (int e = 0; e < 3; ++e) ++directed[key(tri[e], tri[(e + 1) % 3])];
    }
    if (!any) return false;
    for (const auto& [k, n] : directed) {
        if (n != 1) return false;
        const int a = static_cast<int>(k >> 32), b = static_cast<int>(k & 0xffffffffu);
        const auto rev = directed.find(key(b, a));
        if (rev == directed.end() || rev->second != 1) return false;
    }
    return true;
}

double SurfaceMesh::enclosedVolume(int part) const {
    // Relative to a node of the part: projected coordinates are ~1e6 m, and the
    // triple products of raw coordinates would cancel catastrophically.
    double v = 0;
    const P3* origin = nullptr;
    for (std::size_t t = 0; t < triangles.size(); ++t) {
        if (trianglePart[t] != part) continue;
        const auto& [i, j, k] = triangles[t];
        if (!origin) origin = &nodes[i];
        const P3 a = sub(nodes[i], *origin), b = sub(nodes[j], *origin), c = sub(nodes[k], *origin);
        const P3 bc = crossP(b, c);
        v += a[0] * bc[0] + a[1] * bc[1] + a[2] * bc[2];
    }
    return v / 6.0;
}

std::array<double, 3> SurfaceMesh::normal(std::size_t t) const {
    const auto& [i, j, k] = triangles[t];
    P3 c = crossP(sub(nodes[j], nodes[i]), sub(nodes[k], nodes[i]));
    const double n = std::sqrt(c[0] * c[0] + c[1] * c[1] + c[2] * c[2]);
    if (n > 0)
        for (double& x : c) x /= n;
    return c;
}

void SurfaceMesh::append(const SurfaceMesh& other) {
    for (const auto& name : other.partNames)  // check first: fail without a half-done append
        if (name.empty() || partIndex(name) >= 0)
            throw std::invalid_argument("SurfaceMesh: cannot append part '" + name + "': name empty or in use");
    std::vector<int> partMap;
    for (const auto& name : other.partNames) partMap.push_back(addPart(name));
    const int offset = static_cast<int>(nodes.size());
    nodes.insert(nodes.end(), other.nodes.begin(), other.nodes.end());
    for (std::size_t t = 0; t < other.triangles.size(); ++t) {
        const auto& [i, j, k] = other.triangles[t];
        triangles.push_back({i + offset, j + offset, k + offset});
        trianglePart.push_back(partMap[other.trianglePart[t]]);
    }
}

SurfaceMesh SurfaceMesh::extractPart(int part) const {
    SurfaceMesh out;
    const int q = out.addPart(partNames.at(static_cast<std::size_t>(part)));
    std::vector<int> renumber(nodes.size(), -1);
    for (std::size_t t = 0; t < triangles.size(); ++t) {
        if (trianglePart[t] != part) continue;
        std::array<int, 3> tri{};
        for (int c = 0; c < 3; ++c) {
            int& r = renumber[triangles[t][c]];
            if (r < 0) {
                r = static_cast<int>(out.nodes.size());
                out.nodes.push_back(nodes[triangles[t][c]]);
            }
            tri[c] = r;
        }
        out.triangles.push_back(tri);
        out.trianglePart.push_back(q);
    }
    return out;
}

}  // namespace sabo::mesh
