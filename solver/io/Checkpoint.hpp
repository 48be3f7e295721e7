#pragma once
// Checkpoints: the full particle state (every Particles field, float64, in the arrays'
// current order) plus the SolverState, so Solver::resume continues bit-identically.
// One HDF5 file:
//   /particles/<field>   every field of io::forEachParticleField, native type, n x k
//   /state               attributes time, step, wall_impulse; dataset part_forces (parts x 3)
//   /run/<name>          the caller's own bookkeeping (output schedule, accumulators)
//   attributes on /: part_names, material_names (joined by '\n'), fingerprint (a string
//   the caller uses to refuse resuming a changed case).
// Written to "<file>.tmp" and renamed, so an interrupted write leaves the previous
// checkpoint intact.
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "solver/Solver.hpp"

namespace sabo::solver::io {

struct Checkpoint {
    SolverState state;
    std::vector<std::string> partNames, materialNames;
    std::string fingerprint;
    std::map<std::string, std::vector<double>> run;
};

void writeCheckpoint(const std::filesystem::path& file, const Particles& particles, const Checkpoint& checkpoint);

// Restores the particle arrays into `particles` (replacing them) and returns the rest.
// Throws hdf5::Error naming the file when it is missing or incomplete.
Checkpoint readCheckpoint(const std::filesystem::path& file, Particles& particles);

}  // namespace sabo::solver::io
