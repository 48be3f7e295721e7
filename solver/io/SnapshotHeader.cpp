#include "solver/io/SnapshotHeader.hpp"

#include "solver/io/Xdmf.hpp"

namespace sabo::solver::io {

void writeSnapshotHeader(const hdf5::Group& g, const SnapshotHeader& h) {
    g.setAttribute("time", h.time);
    g.setAttribute("step", h.step);
    g.setAttribute("dimension", std::int64_t(h.dim));
    g.setAttribute("materials", joinNames(h.materialNames));
    g.setAttribute("outflow_mass_kg", h.outflow.mass);
    g.setAttribute("outflow_volume_m3", h.outflow.volume);
    g.setAttribute("outflow_count", h.outflow.count);
}

SnapshotHeader readSnapshotHeader(const hdf5::Group& g) {
    SnapshotHeader h{g.doubleAttribute("time"), g.intAttribute("step"), static_cast<int>(g.intAttribute("dimension")),
                     splitNames(g.stringAttribute("materials")), {}};
    if (g.hasAttribute("outflow_count"))
        h.outflow = {g.doubleAttribute("outflow_mass_kg"), g.doubleAttribute("outflow_volume_m3"),
                     g.intAttribute("outflow_count")};
    return h;
}

}  // namespace sabo::solver::io
