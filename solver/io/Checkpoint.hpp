#pragma once
// Checkpoints: the full particle state (every Particles field, float64, in the arrays'
// current order) plus the SolverState, so Solver::resume continues bit-identically.
// One HDF5 file:
//   /particles/<field>   every field of io::forEachParticleField, native type, n x k
//   /state               attributes time, step, wall_impulse, outflow_mass, outflow_volume,
//                        outflow_count (the SPH outflow), contact_step; dataset part_forces (parts x 3)
//   /run/<name>          the caller's own bookkeeping (output schedule, accumulators)
//   /grains/<field>      coupled runs: every field of io::forEachGrainField, n x k
//   /dem                 the DemStepper's state (DemState: Verlet lists, contact springs,
//                        counters, the grains' outflow tally and scales) and the coupling's
//                        step cap; absent without grains
//   attributes on /: part_names, material_names (joined by '\n'), fingerprint (a string
//   the caller uses to refuse resuming a changed case).
// Written to "<file>.tmp" and renamed, so an interrupted write leaves the previous
// checkpoint intact.
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "solver/Solver.hpp"
#include "solver/dem/DemStepper.hpp"

namespace sabo::solver::io {

// The grain half of a coupled run's state (CoupledSolver::resume).
struct GrainCheckpoint {
    dem::Grains grains;
    dem::DemState dem;
    double stepCap = 0.0;  // s, CoupledSolver::stepCap()
};

struct Checkpoint {
    SolverState state;
    std::vector<std::string> partNames, materialNames;
    std::string fingerprint;
    std::map<std::string, std::vector<double>> run;
    std::optional<GrainCheckpoint> grains;
};

void writeCheckpoint(const std::filesystem::path& file, const Particles& particles, const Checkpoint& checkpoint);

// Restores the particle arrays into `particles` (replacing them) and returns the rest.
// Throws hdf5::Error naming the file when it is missing or incomplete.
Checkpoint readCheckpoint(const std::filesystem::path& file, Particles& particles);

}  // namespace sabo::solver::io
