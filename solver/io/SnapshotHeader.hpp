#pragma once
// The attributes every snapshot file carries on its root group, particle and grain series
// alike: time (s), step, dimension and the material names joined by ','.
#include <cstdint>
#include <string>
#include <vector>

#include "solver/io/Hdf5.hpp"

namespace sabo::solver::io {

struct SnapshotHeader {
    double time = 0.0;
    std::int64_t step = 0;
    int dim = 3;
    std::vector<std::string> materialNames;
};

void writeSnapshotHeader(const hdf5::Group& g, const SnapshotHeader& h);
SnapshotHeader readSnapshotHeader(const hdf5::Group& g);

}  // namespace sabo::solver::io
