#include "solver/io/SnapshotHeader.hpp"

#include "solver/io/Xdmf.hpp"

namespace sabo::solver::io {

void writeSnapshotHeader(const hdf5::Group& g, const SnapshotHeader& h) {
    g.setAttribute("time", h.time);
    g.setAttribute("step", h.step);
    g.setAttribute("dimension", std::int64_t(h.dim));
    g.setAttribute("materials", joinNames(h.materialNames));
}

SnapshotHeader readSnapshotHeader(const hdf5::Group& g) {
    return {g.doubleAttribute("time"), g.intAttribute("step"), static_cast<int>(g.intAttribute("dimension")),
            splitNames(g.stringAttribute("materials"))};
}

}  // namespace sabo::solver::io
