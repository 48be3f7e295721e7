#include "pipeline/case/OutputDir.hpp"

#include "core/Error.hpp"

#include <fmt/format.h>

namespace sabo {

StagedOutput::StagedOutput(std::filesystem::path outDir, std::vector<std::string> names, Start start)
    : outDir_(std::move(outDir)), names_(std::move(names)) {
    std::error_code ec;
    createdOutDir_ = !std::filesystem::exists(outDir_);
    std::filesystem::create_directories(outDir_, ec);
    if (ec || !std::filesystem::is_directory(outDir_))
        throw InputError(fmt::format("{}: cannot create the output folder: {}", outDir_.string(), ec.message()));
    for (const auto& n : names_) {
        if (start == Start::Fresh) std::filesystem::remove_all(partial(n));
        std::filesystem::create_directories(partial(n));
    }
    // A continued stage's folder holds the checkpoint it continues from: a resume that
    // fails (before its first step or later) must not delete it.
    kept_ = start == Start::Continue;
}

StagedOutput::~StagedOutput() {
    if (committed_ || kept_) return;
    std::error_code ec;
    for (const auto& n : names_) std::filesystem::remove_all(partial(n), ec);
    if (createdOutDir_ && std::filesystem::is_empty(outDir_, ec)) std::filesystem::remove(outDir_, ec);
}

std::filesystem::path StagedOutput::partial(const std::string& name) const {
    return outDir_ / (name + ".partial");
}

void StagedOutput::commit() {
    for (const auto& n : names_) {
        std::filesystem::remove_all(outDir_ / n);
        std::filesystem::rename(partial(n), outDir_ / n);
    }
    committed_ = true;
}

}  // namespace sabo
