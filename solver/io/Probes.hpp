#pragma once
// The probes file: one CSV row per probe time, the run's time series.
// Columns (SI; 2D runs are per metre of depth, so J/m, N s/m, N/m):
//   time_s, step, dt_s, dt_criterion (cfl/force/viscous/contact/maximum),
//   kinetic_energy_J (slurry + debris), kinetic_energy_slurry_J (SPH particles),
//   kinetic_energy_debris_J (grains, translation + rotation),
//   momentum_x_Ns, momentum_y_Ns, momentum_z_Ns (all particles and grains),
//   then per wall part: <part>_slurry_fx_N, _fy_N, _fz_N, the force of the SPH particles on
//   the part, and <part>_debris_fx_N, _fy_N, _fz_N, that of the grains (0 without grains),
//   each averaged over the interval since the previous row (impulse / interval), which
//   is what a load cell would read, not the noisy force of one step.
// Numbers are written with 17 significant digits, so a resumed run reproduces the rows
// of an uninterrupted one character for character.
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "solver/core/Vec3.hpp"

namespace sabo::solver::io {

struct ProbeRow {
    double time = 0.0, dt = 0.0;
    std::int64_t step = 0;
    std::string criterion;
    double kineticEnergy = 0.0;        // slurry, J
    Vec3 momentum = Vec3::Zero();
    std::vector<Vec3> partForces;      // slurry, per part
    double kineticEnergyDebris = 0.0;  // J
    std::vector<Vec3> debrisForces;    // per part, or empty (zeros)
    std::vector<double> extras;  // one per extra column, in the order given to ProbeFile
};

class ProbeFile {
public:
    // Fresh: writes the header. keepUpToStep >= 0: continues an existing file, keeping the
    // header and the rows with step <= keepUpToStep (later rows came after the checkpoint).
    // extraColumns: further named columns after the part forces (e.g. flow probes of a
    // terrain run: front chainage, depth at monitors), filled from ProbeRow::extras.
    ProbeFile(const std::filesystem::path& file, const std::vector<std::string>& partNames,
              std::int64_t keepUpToStep = -1, const std::vector<std::string>& extraColumns = {});
    void write(const ProbeRow& row);  // flushed at once

private:
    std::filesystem::path file_;
    std::size_t parts_, extras_;
    std::ofstream out_;
};

}  // namespace sabo::solver::io
