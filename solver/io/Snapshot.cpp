#include "solver/io/Snapshot.hpp"

#include <fmt/format.h>

#include <fstream>
#include <sstream>

#include "solver/io/Hdf5.hpp"

namespace sabo::solver::io {
namespace {

std::vector<float> toFloat(const std::vector<double>& v) { return {v.begin(), v.end()}; }
std::vector<float> toFloat(const std::vector<Vec3>& v) {
    std::vector<float> out(3 * v.size());
    for (std::size_t i = 0; i < v.size(); ++i)
        for (int k = 0; k < 3; ++k) out[3 * i + k] = static_cast<float>(v[i][k]);
    return out;
}
// VTK Tensor6 order: xx yy zz xy yz xz.
std::vector<float> toFloat(const std::vector<Sym3>& v) {
    std::vector<float> out(6 * v.size());
    for (std::size_t i = 0; i < v.size(); ++i) {
        const Sym3& s = v[i];
        const double c[6] = {s.xx, s.yy, s.zz, s.xy, s.yz, s.xz};
        for (int k = 0; k < 6; ++k) out[6 * i + k] = static_cast<float>(c[k]);
    }
    return out;
}

std::string join(const std::vector<std::string>& v, char sep) {
    std::string s;
    for (std::size_t i = 0; i < v.size(); ++i) s += (i ? std::string(1, sep) : "") + v[i];
    return s;
}
std::vector<std::string> split(const std::string& s, char sep) {
    std::vector<std::string> out;
    if (s.empty()) return out;
    std::stringstream ss(s);
    for (std::string item; std::getline(ss, item, sep);) out.push_back(item);
    return out;
}

// One field as XDMF sees it.
struct XdmfField {
    const char* name;
    const char* attributeType;  // "" for the geometry
    const char* numberType;
    int precision, components;
};
constexpr XdmfField kFields[] = {
    {"position", "", "Float", 8, 3},          {"velocity", "Vector", "Float", 4, 3},
    {"density", "Scalar", "Float", 4, 1},     {"pressure", "Scalar", "Float", 4, 1},
    {"deviatoric_stress", "Tensor6", "Float", 4, 6}, {"plastic_strain", "Scalar", "Float", 4, 1},
    {"mass", "Scalar", "Float", 8, 1},        {"contact_force", "Vector", "Float", 4, 3},
    {"material", "Scalar", "Int", 4, 1},      {"id", "Scalar", "Int", 8, 1},
};

std::string dataItem(const XdmfField& f, std::size_t n, const std::string& file) {
    const std::string dims = f.components > 1 ? fmt::format("{} {}", n, f.components) : fmt::format("{}", n);
    return fmt::format(R"(<DataItem Dimensions="{}" NumberType="{}" Precision="{}" Format="HDF">{}:/{}</DataItem>)",
                       dims, f.numberType, f.precision, file, f.name);
}

std::string xmlEscape(const std::string& s) {
    std::string out;
    for (char c : s) {
        if (c == '&') out += "&amp;";
        else if (c == '<') out += "&lt;";
        else if (c == '>') out += "&gt;";
        else if (c == '"') out += "&quot;";
        else out += c;
    }
    return out;
}

}  // namespace

void writeSnapshot(const std::filesystem::path& file, const Particles& p, double time, std::int64_t step, int dim,
                   const std::vector<std::string>& materialNames) {
    hdf5::File f = hdf5::File::create(file);
    const hdf5::Group& g = f.root();
    const std::size_t n = p.size();
    g.setAttribute("time", time);
    g.setAttribute("step", step);
    g.setAttribute("dimension", std::int64_t(dim));
    g.setAttribute("materials", join(materialNames, ','));
    g.write("position", reinterpret_cast<const double*>(p.x.data()), {n, 3});
    g.write("velocity", toFloat(p.v).data(), {n, 3});
    g.write("density", toFloat(p.rho));
    g.write("pressure", toFloat(p.p));
    g.write("deviatoric_stress", toFloat(p.s).data(), {n, 6});
    g.write("plastic_strain", toFloat(p.epsp));
    g.write("mass", p.m);
    g.write("contact_force", toFloat(p.fc).data(), {n, 3});
    g.write("material", p.material);
    g.write("id", p.id);
    f.close();
}

Snapshot readSnapshot(const std::filesystem::path& file) {
    const hdf5::File f = hdf5::File::openReadOnly(file);
    const hdf5::Group& g = f.root();
    Snapshot s;
    s.time = g.doubleAttribute("time");
    s.step = g.intAttribute("step");
    s.dim = static_cast<int>(g.intAttribute("dimension"));
    s.materialNames = split(g.stringAttribute("materials"), ',');
    const std::size_t n = g.shape("position").rows;
    Particles& P = s.particles;
    P.x.resize(n);
    g.read("position", reinterpret_cast<double*>(P.x.data()), {n, 3});
    auto vec3 = [&](const char* name, std::vector<Vec3>& out) {
        std::vector<double> d(3 * n);
        g.read(name, d.data(), {n, 3});
        out.resize(n);
        for (std::size_t i = 0; i < n; ++i) out[i] = {d[3 * i], d[3 * i + 1], d[3 * i + 2]};
    };
    auto scalar = [&](const char* name, std::vector<double>& out) {
        out.resize(n);
        g.read(name, out.data(), {n, 0});
    };
    vec3("velocity", P.v);
    vec3("contact_force", P.fc);
    scalar("density", P.rho);
    scalar("pressure", P.p);
    scalar("plastic_strain", P.epsp);
    scalar("mass", P.m);
    std::vector<double> t(6 * n);
    g.read("deviatoric_stress", t.data(), {n, 6});
    P.s.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
        const double* c = &t[6 * i];
        P.s[i] = {c[0], c[1], c[2], c[3], c[5], c[4]};  // VTK xx yy zz xy yz xz -> Sym3 xx yy zz xy xz yz
    }
    P.material.resize(n);
    g.read("material", P.material.data(), {n, 0});
    P.id.resize(n);
    g.read("id", P.id.data(), {n, 0});
    P.a.assign(n, Vec3::Zero());
    P.drho.assign(n, 0.0);
    P.muEff.assign(n, 0.0);
    return s;
}

void writeXdmf(const std::filesystem::path& xdmfFile, const std::vector<SnapshotInfo>& snapshots) {
    std::ostringstream x;
    x << "<?xml version=\"1.0\" ?>\n<!DOCTYPE Xdmf SYSTEM \"Xdmf.dtd\" []>\n"
         "<Xdmf Version=\"3.0\" xmlns:xi=\"http://www.w3.org/2001/XInclude\">\n <Domain>\n"
         "  <Grid Name=\"particles\" GridType=\"Collection\" CollectionType=\"Temporal\">\n";
    for (const SnapshotInfo& s : snapshots) {
        const std::string file = xmlEscape(s.file.generic_string());
        x << fmt::format("   <Grid Name=\"step_{}\" GridType=\"Uniform\">\n", s.step)
          << fmt::format("    <Time Value=\"{:.17g}\"/>\n", s.time)
          << fmt::format("    <Topology TopologyType=\"Polyvertex\" NumberOfElements=\"{}\" NodesPerElement=\"1\"/>\n",
                         s.count);
        for (const XdmfField& f : kFields) {
            if (std::string(f.attributeType).empty())
                x << "    <Geometry GeometryType=\"XYZ\">\n     " << dataItem(f, s.count, file) << "\n    </Geometry>\n";
            else
                x << fmt::format("    <Attribute Name=\"{}\" AttributeType=\"{}\" Center=\"Node\">\n     ", f.name,
                                 f.attributeType)
                  << dataItem(f, s.count, file) << "\n    </Attribute>\n";
        }
        x << "   </Grid>\n";
    }
    x << "  </Grid>\n </Domain>\n</Xdmf>\n";
    const std::filesystem::path tmp = xdmfFile.string() + ".tmp";
    {
        std::ofstream out(tmp);
        out << x.str();
        if (!out) throw std::runtime_error(tmp.string() + ": cannot write the XDMF file");
    }
    std::filesystem::rename(tmp, xdmfFile);
}

SnapshotSeries::SnapshotSeries(std::filesystem::path dir, int dim, std::vector<std::string> materialNames)
    : dir_(std::move(dir)), dim_(dim), materialNames_(std::move(materialNames)) {
    std::filesystem::create_directories(dir_ / "snapshots");
}

std::filesystem::path SnapshotSeries::fileName(std::size_t index) const {
    return std::filesystem::path("snapshots") / fmt::format("particles_{:06d}.h5", index);
}

void SnapshotSeries::resumeAfter(std::size_t count) {
    list_.clear();
    for (std::size_t k = 0; k < count; ++k) {
        const auto rel = fileName(k);
        const hdf5::File f = hdf5::File::openReadOnly(dir_ / rel);
        list_.push_back({rel, f.root().doubleAttribute("time"), f.root().intAttribute("step"),
                         f.root().shape("position").rows});
    }
    for (std::size_t k = count; std::filesystem::exists(dir_ / fileName(k)); ++k) std::filesystem::remove(dir_ / fileName(k));
    writeXdmf(xdmfFile(), list_);
}

void SnapshotSeries::write(const Particles& p, double time, std::int64_t step) {
    const auto rel = fileName(list_.size());
    writeSnapshot(dir_ / rel, p, time, step, dim_, materialNames_);
    list_.push_back({rel, time, step, p.size()});
    writeXdmf(xdmfFile(), list_);
}

}  // namespace sabo::solver::io
