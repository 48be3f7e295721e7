#include "solver/io/Walls.hpp"

#include <fmt/format.h>

#include <fstream>

#include "solver/io/Hdf5.hpp"

namespace sabo::solver::io {

void writeWalls(const std::filesystem::path& dir, const std::vector<TriangleSurface>& surfaces) {
    std::vector<double> nodes;
    std::vector<std::int32_t> triangles, part;
    std::string names;
    int nodeOffset = 0, partOffset = 0;
    for (const auto& s : surfaces) {
        for (const Vec3& x : s.nodes) nodes.insert(nodes.end(), {x.x(), x.y(), x.z()});
        for (std::size_t t = 0; t < s.triangles.size(); ++t) {
            for (int k : s.triangles[t]) triangles.push_back(nodeOffset + k);
            part.push_back(partOffset + s.part[t]);
        }
        for (const auto& n : s.partNames) names += (names.empty() ? "" : "\n") + n;
        nodeOffset += static_cast<int>(s.nodes.size());
        partOffset += static_cast<int>(s.partNames.size());
    }
    const std::size_t nn = nodes.size() / 3, nt = part.size();
    {
        hdf5::File f = hdf5::File::create(dir / "walls.h5");
        f.root().setAttribute("part_names", names);
        f.root().write("nodes", nodes.data(), {nn, 3});
        f.root().write("triangles", triangles.data(), {nt, 3});
        f.root().write("part", part);
        f.close();
    }
    std::ofstream x(dir / "walls.xdmf");
    x << "<?xml version=\"1.0\" ?>\n<!DOCTYPE Xdmf SYSTEM \"Xdmf.dtd\" []>\n<Xdmf Version=\"3.0\">\n <Domain>\n"
      << "  <Grid Name=\"walls\" GridType=\"Uniform\">\n"
      << fmt::format("   <Topology TopologyType=\"Triangle\" NumberOfElements=\"{}\">\n", nt)
      << fmt::format("    <DataItem Dimensions=\"{} 3\" NumberType=\"Int\" Precision=\"4\" Format=\"HDF\">walls.h5:/triangles"
                     "</DataItem>\n   </Topology>\n", nt)
      << "   <Geometry GeometryType=\"XYZ\">\n"
      << fmt::format("    <DataItem Dimensions=\"{} 3\" NumberType=\"Float\" Precision=\"8\" Format=\"HDF\">walls.h5:/nodes"
                     "</DataItem>\n   </Geometry>\n", nn)
      << "   <Attribute Name=\"part\" AttributeType=\"Scalar\" Center=\"Cell\">\n"
      << fmt::format("    <DataItem Dimensions=\"{}\" NumberType=\"Int\" Precision=\"4\" Format=\"HDF\">walls.h5:/part"
                     "</DataItem>\n   </Attribute>\n", nt)
      << "  </Grid>\n </Domain>\n</Xdmf>\n";
    if (!x) throw std::runtime_error((dir / "walls.xdmf").string() + ": cannot write");
}

}  // namespace sabo::solver::io
