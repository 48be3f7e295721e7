#include "solver/io/Probes.hpp"

#include <fmt/format.h>

#include <sstream>
#include <stdexcept>

namespace sabo::solver::io {

ProbeFile::ProbeFile(const std::filesystem::path& file, const std::vector<std::string>& partNames,
                     std::int64_t keepUpToStep, const std::vector<std::string>& extraColumns)
    : file_(file), parts_(partNames.size()), extras_(extraColumns.size()) {
    std::string header = "time_s,step,dt_s,dt_criterion,kinetic_energy_J,kinetic_energy_slurry_J,kinetic_energy_debris_J,"
                         "momentum_x_Ns,momentum_y_Ns,momentum_z_Ns";
    for (const auto& p : partNames)
        header += fmt::format(",{0}_slurry_fx_N,{0}_slurry_fy_N,{0}_slurry_fz_N,{0}_debris_fx_N,{0}_debris_fy_N,"
                              "{0}_debris_fz_N",
                              p);
    for (const auto& c : extraColumns) header += "," + c;
    std::string kept = header + "\n";
    if (keepUpToStep >= 0) {
        std::ifstream in(file);
        if (!in) throw std::runtime_error(file.string() + ": cannot read the probes file to continue it");
        std::string line;
        std::getline(in, line);
        if (line != header)
            throw std::runtime_error(file.string() + ": the probes file's columns differ from this run's wall parts");
        while (std::getline(in, line)) {
            const auto a = line.find(','), b = line.find(',', a + 1);
            if (a == std::string::npos || b == std::string::npos) break;  // a torn last line
            if (std::stoll(line.substr(a + 1, b - a - 1)) > keepUpToStep) break;
            kept += line + "\n";
        }
    }
    out_.open(file, std::ios::trunc);
    out_ << kept;
    out_.flush();
    if (!out_) throw std::runtime_error(file.string() + ": cannot write the probes file");
}

void ProbeFile::write(const ProbeRow& r) {
    if (r.partForces.size() != parts_) throw std::logic_error("ProbeFile::write: wrong number of part forces");
    if (!r.debrisForces.empty() && r.debrisForces.size() != parts_)
        throw std::logic_error("ProbeFile::write: wrong number of debris part forces");
    if (r.extras.size() != extras_) throw std::logic_error("ProbeFile::write: wrong number of extra columns");
    std::string line = fmt::format("{:.17g},{},{:.17g},{},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g}", r.time,
                                   r.step, r.dt, r.criterion, r.kineticEnergy + r.kineticEnergyDebris, r.kineticEnergy,
                                   r.kineticEnergyDebris, r.momentum.x(), r.momentum.y(), r.momentum.z());
    for (std::size_t k = 0; k < parts_; ++k) {
        const Vec3& f = r.partForces[k];
        const Vec3 d = r.debrisForces.empty() ? Vec3::Zero() : r.debrisForces[k];
        line += fmt::format(",{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g}", f.x(), f.y(), f.z(), d.x(), d.y(), d.z());
    }
    for (double v : r.extras) line += fmt::format(",{:.17g}", v);
    out_ << line << '\n';
    out_.flush();
    if (!out_) throw std::runtime_error(file_.string() + ": cannot write the probes file");
}

}  // namespace sabo::solver::io
