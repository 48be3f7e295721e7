#include "pipeline/analyse/ProbeTable.hpp"

#include "core/Error.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

namespace sabo::analysis {

namespace {
std::vector<std::string> splitCsv(const std::string& line) {
    std::vector<std::string> cells;
    std::stringstream ss(line);
    std::string cell;
    while (std::getline(ss, cell, ',')) cells.push_back(cell);
    if (!line.empty() && line.back() == ',') cells.emplace_back();
    return cells;
}

double number(const std::string& cell) {
    char* end = nullptr;
    const double v = std::strtod(cell.c_str(), &end);
    return end != cell.c_str() && *end == '\0' ? v : NAN;
}
}  // namespace

ProbeTable ProbeTable::read(const std::filesystem::path& file) {
    std::ifstream in(file);
    if (!in) throw InputError(fmt::format("{}: not found (simulate writes it; is the run complete?)", file.string()));
    ProbeTable t;
    t.file_ = file;
    std::string line;
    if (!std::getline(in, line)) throw InputError(fmt::format("{}: empty, expected a header line", file.string()));
    t.names_ = splitCsv(line);
    t.columns_.resize(t.names_.size());
    if (std::find(t.names_.begin(), t.names_.end(), "time_s") == t.names_.end())
        throw InputError(fmt::format("{}: no time_s column in the header", file.string()));
    for (std::size_t row = 2; std::getline(in, line); ++row) {
        if (line.empty()) continue;
        const auto cells = splitCsv(line);
        if (cells.size() != t.names_.size())
            throw InputError(fmt::format("{}: line {} has {} cells, the header {}", file.string(), row, cells.size(),
                                         t.names_.size()));
        for (std::size_t c = 0; c < cells.size(); ++c) t.columns_[c].push_back(number(cells[c]));
    }
    return t;
}

bool ProbeTable::has(const std::string& column) const {
    return std::find(names_.begin(), names_.end(), column) != names_.end();
}

const std::vector<double>& ProbeTable::column(const std::string& name) const {
    const auto it = std::find(names_.begin(), names_.end(), name);
    if (it == names_.end()) throw InputError(fmt::format("{}: no column '{}'", file_.string(), name));
    return columns_[static_cast<std::size_t>(it - names_.begin())];
}

std::optional<ProbeTable::Force> ProbeTable::force(const std::string& part, Phase phase) const {
    std::vector<std::string> prefixes;
    if (phase == Phase::Slurry) prefixes = {part + "_slurry_", part + "_"};
    else prefixes = {part + "_debris_"};
    for (const auto& p : prefixes)
        if (has(p + "fx_N") && has(p + "fy_N") && has(p + "fz_N"))
            return Force{column(p + "fx_N"), column(p + "fy_N"), column(p + "fz_N")};
    return std::nullopt;
}

}  // namespace sabo::analysis
