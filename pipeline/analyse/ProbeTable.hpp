#pragma once
// probes.csv of a simulate run read back by column name (solver/io/Probes.hpp documents
// the columns). Text cells (dt_criterion) read as NaN. Wall forces are looked up under
// both namings: `<part>_fx_N` (SPH-only runs, the slurry's force) and, once the grains
// are coupled, `<part>_slurry_fx_N` and `<part>_debris_fx_N`.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace sabo::analysis {

class ProbeTable {
public:
    // Throws InputError naming the file when it is missing, has no time_s column or a
    // row whose cell count differs from the header's.
    static ProbeTable read(const std::filesystem::path& file);

    const std::filesystem::path& file() const { return file_; }
    bool has(const std::string& column) const;
    // Throws InputError naming the file and the column when it is absent.
    const std::vector<double>& column(const std::string& name) const;
    const std::vector<double>& time() const { return column("time_s"); }
    std::size_t rows() const { return columns_.empty() ? 0 : columns_.front().size(); }

    enum class Phase { Slurry, Debris };
    // Force components (N) of the phase on the part per row; nullopt when the file has
    // no such columns (debris forces before the coupling).
    struct Force {
        std::vector<double> fx, fy, fz;
    };
    std::optional<Force> force(const std::string& part, Phase phase) const;

private:
    std::filesystem::path file_;
    std::vector<std::string> names_;
    std::vector<std::vector<double>> columns_;
};

}  // namespace sabo::analysis
