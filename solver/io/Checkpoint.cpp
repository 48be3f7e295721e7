#include "solver/io/Checkpoint.hpp"

#include <sstream>

#include "solver/io/Hdf5.hpp"
#include "solver/io/ParticleFields.hpp"

namespace sabo::solver::io {
namespace {

std::string joinLines(const std::vector<std::string>& v) {
    std::string s;
    for (std::size_t i = 0; i < v.size(); ++i) s += (i ? "\n" : "") + v[i];
    return s;
}
std::vector<std::string> splitLines(const std::string& s) {
    std::vector<std::string> out;
    if (s.empty()) return out;
    std::stringstream ss(s);
    for (std::string line; std::getline(ss, line);) out.push_back(line);
    return out;
}

// The scalar type HDF5 stores for a field's element type.
template <class T>
struct Scalar {
    using type = T;
};
template <> struct Scalar<Vec3> { using type = double; };
template <> struct Scalar<Sym3> { using type = double; };

}  // namespace

void writeCheckpoint(const std::filesystem::path& file, const Particles& particles, const Checkpoint& c) {
    const std::filesystem::path tmp = file.string() + ".tmp";
    {
        hdf5::File f = hdf5::File::create(tmp);
        const hdf5::Group& root = f.root();
        root.setAttribute("part_names", joinLines(c.partNames));
        root.setAttribute("material_names", joinLines(c.materialNames));
        root.setAttribute("fingerprint", c.fingerprint);
        const std::size_t n = particles.size();
        const hdf5::Group pg = root.createGroup("particles");
        forEachParticleField(particles, [&](const char* name, const auto& field) {
            using T = typename std::decay_t<decltype(field)>::value_type;
            constexpr int k = componentsOf<T>();
            pg.write(name, reinterpret_cast<const typename Scalar<T>::type*>(field.data()), {n, k > 1 ? std::size_t(k) : 0});
        });
        const hdf5::Group sg = root.createGroup("state");
        sg.setAttribute("time", c.state.time);
        sg.setAttribute("step", c.state.step);
        sg.setAttribute("wall_impulse", std::vector<double>(c.state.wallImpulse.data(), c.state.wallImpulse.data() + 3));
        sg.write("part_forces", reinterpret_cast<const double*>(c.state.partForces.data()), {c.state.partForces.size(), 3});
        const hdf5::Group rg = root.createGroup("run");
        for (const auto& [name, values] : c.run) rg.write(name, values);
        f.close();
    }
    std::filesystem::rename(tmp, file);
}

Checkpoint readCheckpoint(const std::filesystem::path& file, Particles& particles) {
    const hdf5::File f = hdf5::File::openReadOnly(file);
    const hdf5::Group& root = f.root();
    Checkpoint c;
    c.partNames = splitLines(root.stringAttribute("part_names"));
    c.materialNames = splitLines(root.stringAttribute("material_names"));
    c.fingerprint = root.stringAttribute("fingerprint");
    const hdf5::Group pg = root.group("particles");
    const std::size_t n = pg.shape("position").rows;
    forEachParticleField(particles, [&](const char* name, auto& field) {
        using T = typename std::decay_t<decltype(field)>::value_type;
        constexpr int k = componentsOf<T>();
        field.resize(n);
        pg.read(name, reinterpret_cast<typename Scalar<T>::type*>(field.data()), {n, k > 1 ? std::size_t(k) : 0});
    });
    const hdf5::Group sg = root.group("state");
    c.state.time = sg.doubleAttribute("time");
    c.state.step = sg.intAttribute("step");
    const std::vector<double> J = sg.doublesAttribute("wall_impulse");
    if (J.size() != 3) throw hdf5::Error(sg.where() + "@wall_impulse: expected 3 components");
    c.state.wallImpulse = {J[0], J[1], J[2]};
    const std::size_t parts = sg.shape("part_forces").rows;
    c.state.partForces.resize(parts);
    sg.read("part_forces", reinterpret_cast<double*>(c.state.partForces.data()), {parts, 3});
    const hdf5::Group rg = root.group("run");
    for (const std::string& name : rg.names()) c.run[name] = rg.read<double>(name);
    return c;
}

}  // namespace sabo::solver::io
