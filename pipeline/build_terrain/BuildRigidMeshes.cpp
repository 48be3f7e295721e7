#include "pipeline/build_terrain/BuildRigidMeshes.hpp"

#include "mesh/SurfaceMesh.hpp"
#include "pipeline/case/OutputDir.hpp"
#include "pipeline/rigid/RigidParts.hpp"
#include "core/Error.hpp"

#include <fmt/format.h>
#include <nlohmann/json.hpp>
#include <spdlog/spdlog.h>

#include <fstream>

namespace sabo {

void buildRigidMeshes(const CaseFile& cf, const std::filesystem::path& outDir) {
    const std::vector<RigidPart> rigids = readRigidParts(cf);
    if (rigids.empty())
        throw InputError(fmt::format("{}: no [terrain] table and no [[rigid]] parts: nothing for build-terrain to build",
                                     cf.file().string()));
    StagedOutput staged(outDir, {"mesh"});
    mesh::SurfaceMesh all;
    nlohmann::json parts = nlohmann::json::array();
    for (const RigidPart& r : rigids) {
        const solver::TriangleSurface& s = r.surface;
        mesh::SurfaceMesh m;
        std::vector<int> index;
        for (const auto& name : s.partNames) index.push_back(m.addPart(name));
        for (const auto& n : s.nodes) m.nodes.push_back({n.x(), n.y(), n.z()});
        for (std::size_t t = 0; t < s.triangles.size(); ++t) {
            m.triangles.push_back(s.triangles[t]);
            m.trianglePart.push_back(index[s.part[t]]);
        }
        for (int p = 0; p < static_cast<int>(m.partNames.size()); ++p) {
            spdlog::info("  {} ({}): part {}, {} triangles, {:.4g} m2", r.key, r.type, m.partNames[p],
                         m.triangleCount(p), m.area(p));
            parts.push_back({{"rigid", r.key}, {"type", r.type}, {"part", m.partNames[p]},
                             {"triangles", m.triangleCount(p)}, {"area_m2", m.area(p)}});
        }
        all.append(m);
    }
    const auto dir = staged.partial("mesh");
    mesh::writeMsh(all, dir / "rigid.msh");
    std::ofstream(dir / "summary.json") << nlohmann::json{{"case", cf.file().string()}, {"parts", parts}}.dump(2) << "\n";
    staged.commit();
    spdlog::info("build-terrain: {} rigid parts → {}", parts.size(), (outDir / "mesh" / "rigid.msh").string());
}

}  // namespace sabo
