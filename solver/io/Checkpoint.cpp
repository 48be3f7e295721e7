#include "solver/io/Checkpoint.hpp"

#include <cerrno>
#include <cstring>
#include <sstream>

#include <fcntl.h>
#include <unistd.h>

#include <fmt/format.h>

#include "solver/io/GrainFields.hpp"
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

std::vector<Vec3> readVec3s(const hdf5::Group& g, const std::string& name) {
    const std::size_t n = g.shape(name).rows;
    std::vector<Vec3> v(n);
    g.read(name, reinterpret_cast<double*>(v.data()), {n, 3});
    return v;
}
void writeVec3s(const hdf5::Group& g, const std::string& name, const std::vector<Vec3>& v) {
    g.write(name, reinterpret_cast<const double*>(v.data()), {v.size(), 3});
}
template <class To, class From>
std::vector<To> convert(const std::vector<From>& v) {
    return {v.begin(), v.end()};
}

// The outflow tally as attributes outflow_mass, outflow_volume, outflow_count (absent in
// checkpoints written before the outflow boundary: nothing has left).
void writeOutflow(const hdf5::Group& g, const OutflowTally& t) {
    g.setAttribute("outflow_mass", t.mass);
    g.setAttribute("outflow_volume", t.volume);
    g.setAttribute("outflow_count", t.count);
}
OutflowTally readOutflow(const hdf5::Group& g) {
    OutflowTally t;
    if (!g.hasAttribute("outflow_count")) return t;
    t.mass = g.doubleAttribute("outflow_mass");
    t.volume = g.doubleAttribute("outflow_volume");
    t.count = g.intAttribute("outflow_count");
    return t;
}

void writeGrains(const hdf5::Group& root, const GrainCheckpoint& c) {
    const hdf5::Group gg = root.createGroup("grains");
    const std::size_t n = c.grains.size();
    forEachGrainField(c.grains, [&](const char* name, const auto& field) {
        using T = typename std::decay_t<decltype(field)>::value_type;
        constexpr int k = componentsOf<T>();
        gg.write(name, reinterpret_cast<const typename Scalar<T>::type*>(field.data()), {n, k > 1 ? std::size_t(k) : 0});
    });
    const dem::DemState& d = c.dem;
    const hdf5::Group dg = root.createGroup("dem");
    dg.setAttribute("time", d.time);
    dg.setAttribute("substeps", d.substeps);
    dg.setAttribute("rebuilds", d.rebuilds);
    dg.setAttribute("forces_valid", std::int64_t(d.forcesValid));
    dg.setAttribute("step_cap", c.stepCap);
    dg.setAttribute("contact_substep", d.contactSubstep);
    dg.setAttribute("history_capacity", std::int64_t(d.history.capacity));
    writeOutflow(dg, d.outflow);
    dg.setAttribute("radius_scale", d.radiusScale);
    dg.setAttribute("contact_duration", d.contactDuration);
    writeVec3s(dg, "x_at_build", d.xAtBuild);
    dg.write("neighbour_start", convert<std::int64_t>(d.neighbourStart));
    dg.write("neighbours", convert<std::int64_t>(d.neighbours));
    writeVec3s(dg, "part_forces", d.partForce);
    dg.write("history_count", convert<std::int32_t>(d.history.count));
    dg.write("history_key", d.history.key);
    static_assert(sizeof(dem::ContactSprings) == 6 * sizeof(double));
    dg.write("history_springs", reinterpret_cast<const double*>(d.history.spring.data()), {d.history.spring.size(), 6});
}

GrainCheckpoint readGrains(const hdf5::Group& root) {
    GrainCheckpoint c;
    const hdf5::Group gg = root.group("grains");
    const std::size_t n = gg.shape("position").rows;
    forEachGrainField(c.grains, [&](const char* name, auto& field) {
        using T = typename std::decay_t<decltype(field)>::value_type;
        constexpr int k = componentsOf<T>();
        field.resize(n);
        gg.read(name, reinterpret_cast<typename Scalar<T>::type*>(field.data()), {n, k > 1 ? std::size_t(k) : 0});
    });
    const hdf5::Group dg = root.group("dem");
    dem::DemState& d = c.dem;
    d.time = dg.doubleAttribute("time");
    d.substeps = dg.intAttribute("substeps");
    d.rebuilds = dg.intAttribute("rebuilds");
    d.forcesValid = dg.intAttribute("forces_valid") != 0;
    c.stepCap = dg.doubleAttribute("step_cap");
    if (dg.hasAttribute("contact_substep")) d.contactSubstep = dg.doubleAttribute("contact_substep");  // else older
    d.history.capacity = static_cast<int>(dg.intAttribute("history_capacity"));
    d.outflow = readOutflow(dg);
    if (dg.hasAttribute("radius_scale")) d.radiusScale = dg.doubleAttribute("radius_scale");  // else older: 0
    if (dg.hasAttribute("contact_duration")) d.contactDuration = dg.doubleAttribute("contact_duration");
    d.xAtBuild = readVec3s(dg, "x_at_build");
    d.neighbourStart = convert<std::uint32_t>(dg.read<std::int64_t>("neighbour_start"));
    d.neighbours = convert<std::uint32_t>(dg.read<std::int64_t>("neighbours"));
    d.partForce = readVec3s(dg, "part_forces");
    d.history.count = convert<int>(dg.read<std::int32_t>("history_count"));
    d.history.key = dg.read<std::int64_t>("history_key");
    const std::size_t slots = dg.shape("history_springs").rows;
    d.history.spring.resize(slots);
    dg.read("history_springs", reinterpret_cast<double*>(d.history.spring.data()), {slots, 6});
    return c;
}

}  // namespace

namespace {
// fsync a file or a directory; throws hdf5::Error naming it when the system refuses.
void syncToDisk(const std::filesystem::path& path) {
    const int fd = ::open(path.c_str(), O_RDONLY);
    if (fd < 0) throw hdf5::Error(fmt::format("{}: cannot open to sync it to disk ({})", path.string(), std::strerror(errno)));
    const int rc = ::fsync(fd), err = errno;
    ::close(fd);
    if (rc != 0) throw hdf5::Error(fmt::format("{}: cannot sync it to disk ({})", path.string(), std::strerror(err)));
}
}  // namespace

void writeCheckpoint(const std::filesystem::path& file, const Particles& particles, const Checkpoint& c) {
    const std::filesystem::path tmp = file.string() + ".tmp";
    try {
        hdf5::File f = hdf5::File::create(tmp);
        {  // the groups closed before the file, so that its close writes everything and reports a failure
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
            writeOutflow(sg, c.state.outflow);
            sg.setAttribute("contact_step", c.state.contactStep);
            const hdf5::Group rg = root.createGroup("run");
            for (const auto& [name, values] : c.run) rg.write(name, values);
            if (c.grains) writeGrains(root, *c.grains);
        }
        f.close();
        // Read it back before it replaces the last good one, and have it on the disk first.
        Particles check;
        readCheckpoint(tmp, check);
        syncToDisk(tmp);
    } catch (const std::exception& e) {
        std::error_code ignored;
        std::filesystem::remove(tmp, ignored);
        throw hdf5::Error(fmt::format("{}: the checkpoint could not be written ({}); the previous checkpoint, if any, "
                                      "is kept",
                                      file.string(), e.what()));
    }
    std::filesystem::rename(tmp, file);
    syncToDisk(file.parent_path().empty() ? std::filesystem::path(".") : file.parent_path());  // the rename itself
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
    c.state.outflow = readOutflow(sg);
    if (sg.hasAttribute("contact_step")) c.state.contactStep = sg.doubleAttribute("contact_step");  // else older: 0
    const hdf5::Group rg = root.group("run");
    for (const std::string& name : rg.names()) c.run[name] = rg.read<double>(name);
    if (root.exists("grains")) c.grains = readGrains(root);
    return c;
}

}  // namespace sabo::solver::io
