// writeMsh / readMsh (declared in SurfaceMesh.hpp): SurfaceMesh <-> MSH 4.1.
#include "mesh/Gmsh.hpp"
#include "mesh/GmshMeshData.hpp"
#include "mesh/SurfaceMesh.hpp"
#include "core/Error.hpp"

#include <gmsh.h>

#include <fmt/format.h>

#include <map>
#include <set>
#include <stdexcept>
#include <system_error>

namespace sabo::mesh {
namespace {

constexpr int kTriangle3 = 2;  // MSH element type of the 3-node triangle
// Parts become discrete entities tagged from here (surface and volume alike), a
// range of their own, clear of the small tags OCC and geo entities get when
// other geometry is added to the same model.
constexpr int kPartEntityTag0 = 100001;

void checkConsistent(const SurfaceMesh& m) {
    if (m.trianglePart.size() != m.triangles.size())
        throw std::invalid_argument("writeMsh: trianglePart must have one entry per triangle");
    for (std::size_t t = 0; t < m.triangles.size(); ++t) {
        if (m.trianglePart[t] < 0 || m.trianglePart[t] >= static_cast<int>(m.partNames.size()))
            throw std::invalid_argument(fmt::format("writeMsh: triangle {} has no valid part", t));
        for (int v : m.triangles[t])
            if (v < 0 || v >= static_cast<int>(m.nodes.size()))
                throw std::invalid_argument(fmt::format("writeMsh: triangle {} uses node {} of {}", t, v, m.nodes.size()));
    }
}

// Log lines gmsh reported as errors while f ran (gmsh 4.8 does not throw for
// unreadable files, it only logs).
template <class F>
std::vector<std::string> loggedErrors(F&& f) {
    gmsh::logger::start();
    try {
        f();
    } catch (...) {
        gmsh::logger::stop();
        throw;
    }
    std::vector<std::string> log, errors;
    gmsh::logger::get(log);
    gmsh::logger::stop();
    for (const auto& line : log)
        if (line.rfind("Error", 0) == 0) errors.push_back(line);
    return errors;
}

}  // namespace

void writeMsh(const SurfaceMesh& mesh, const std::filesystem::path& path) {
    checkConsistent(mesh);
    const std::filesystem::path tmp = path.parent_path() / (path.filename().string() + ".partial.msh");
    {
        GmshSession session;
        GmshModel model("msh-write");
        gmshCall("write " + path.string(), [&] {
            const std::size_t parts = mesh.partNames.size();
            // Each node goes to the entity of the first part that uses it.
            std::vector<int> owner(mesh.nodes.size(), -1);
            std::vector<std::vector<std::size_t>> elemTags(parts), elemNodes(parts);
            for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
                const int p = mesh.trianglePart[t];
                elemTags[p].push_back(t + 1);
                for (int v : mesh.triangles[t]) {
                    elemNodes[p].push_back(static_cast<std::size_t>(v) + 1);
                    if (owner[v] < 0) owner[v] = p;
                }
            }
            std::vector<std::vector<std::size_t>> nodeTags(parts);
            std::vector<std::vector<double>> coords(parts);
            for (std::size_t v = 0; v < mesh.nodes.size(); ++v) {
                if (owner[v] < 0) continue;
                nodeTags[owner[v]].push_back(v + 1);
                coords[owner[v]].insert(coords[owner[v]].end(), mesh.nodes[v].begin(), mesh.nodes[v].end());
            }
            for (std::size_t p = 0; p < parts; ++p) {
                const int tag = kPartEntityTag0 + static_cast<int>(p);
                gmsh::model::addDiscreteEntity(2, tag);
                gmsh::model::mesh::addNodes(2, tag, nodeTags[p], coords[p]);
            }
            for (std::size_t p = 0; p < parts; ++p) {  // after all nodes: elements may use nodes of earlier parts
                const int tag = kPartEntityTag0 + static_cast<int>(p);
                gmsh::model::mesh::addElementsByType(tag, kTriangle3, elemTags[p], elemNodes[p]);
                gmsh::model::addPhysicalGroup(2, {tag}, static_cast<int>(p) + 1);
                gmsh::model::setPhysicalName(2, static_cast<int>(p) + 1, mesh.partNames[p]);
                if (mesh.isClosed(static_cast<int>(p))) {  // a solid: its volume, bounded by the part
                    gmsh::model::addDiscreteEntity(3, tag, {tag});
                    gmsh::model::addPhysicalGroup(3, {tag}, static_cast<int>(p) + 1);
                    gmsh::model::setPhysicalName(3, static_cast<int>(p) + 1, mesh.partNames[p]);
                }
            }
            gmsh::option::setNumber("Mesh.MshFileVersion", 4.1);
            gmsh::option::setNumber("Mesh.Binary", 0);
            gmsh::option::setNumber("Mesh.SaveAll", 0);
            const auto errors = loggedErrors([&] { gmsh::write(tmp.string()); });
            if (!errors.empty()) throw std::runtime_error(errors.front());
        });
    }
    std::error_code ec;
    if (!std::filesystem::exists(tmp, ec)) throw std::runtime_error(path.string() + ": gmsh wrote no file");
    std::filesystem::rename(tmp, path, ec);
    if (ec) {
        std::filesystem::remove(tmp, ec);
        throw std::runtime_error(fmt::format("{}: cannot move the written mesh into place", path.string()));
    }
}

SurfaceMesh readMsh(const std::filesystem::path& path) {
    if (!std::filesystem::is_regular_file(path)) throw InputError(path.string() + ": no such mesh file");
    GmshSession session;
    GmshModel model("msh-read");
    return gmshCall("read " + path.string(), [&] {
        const auto errors = loggedErrors([&] { gmsh::merge(path.string()); });
        if (!errors.empty()) throw InputError(fmt::format("{}: not a readable mesh file ({})", path.string(), errors.front()));

        std::vector<std::string> names;
        std::map<int, int> entityPart;  // surface entity -> part (first physical group wins)
        gmsh::vectorpair groups;
        gmsh::model::getPhysicalGroups(groups, 2);
        for (const auto& [dim, ptag] : groups) {
            std::string name;
            gmsh::model::getPhysicalName(dim, ptag, name);
            if (name.empty()) name = fmt::format("physical_{}", ptag);
            std::vector<int> entities;
            gmsh::model::getEntitiesForPhysicalGroup(dim, ptag, entities);
            names.push_back(name);
            for (int e : entities) entityPart.emplace(e, static_cast<int>(names.size()) - 1);
        }
        gmsh::vectorpair surfaces;
        gmsh::model::getEntities(surfaces, 2);
        std::vector<std::size_t> elemTags, elemNodes;
        std::vector<int> parts;
        for (const auto& [dim, tag] : surfaces) {
            std::vector<int> types;
            gmsh::model::mesh::getElementTypes(types, dim, tag);
            for (int type : types)
                if (type != kTriangle3)
                    throw InputError(fmt::format("{}: surface {} has elements of MSH type {}; only 3-node "
                                                 "triangles (type 2) are supported",
                                                 path.string(), tag, type));
            std::vector<std::size_t> et, en;
            gmsh::model::mesh::getElementsByType(kTriangle3, et, en, tag);
            if (et.empty()) continue;
            auto it = entityPart.find(tag);
            if (it == entityPart.end()) {
                names.push_back(fmt::format("surface_{}", tag));
                it = entityPart.emplace(tag, static_cast<int>(names.size()) - 1).first;
            }
            elemTags.insert(elemTags.end(), et.begin(), et.end());
            elemNodes.insert(elemNodes.end(), en.begin(), en.end());
            parts.insert(parts.end(), et.size(), it->second);
        }
        SurfaceMesh mesh = assembleTriangles(elemTags, elemNodes, parts);
        for (const auto& n : names) {
            if (mesh.partIndex(n) >= 0)
                throw InputError(fmt::format("{}: two physical surfaces are named '{}'", path.string(), n));
            mesh.partNames.push_back(n);
        }
        return mesh;
    });
}

}  // namespace sabo::mesh
