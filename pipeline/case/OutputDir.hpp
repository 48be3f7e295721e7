#pragma once
// Stage outputs are written into DIR/<name>.partial/ and renamed to DIR/<name>/
// only when the whole stage succeeded, so a failed run never leaves a folder
// that looks complete (docs/architecture.md rule 7).
#include <filesystem>
#include <string>
#include <vector>

namespace sabo {

class StagedOutput {
public:
    // Fresh: empties DIR/<name>.partial first. Continue: keeps what an interrupted run
    // left there (simulate --resume).
    enum class Start { Fresh, Continue };
    StagedOutput(std::filesystem::path outDir, std::vector<std::string> names, Start start = Start::Fresh);
    // Removes the .partial folders (and an empty new DIR) unless commit() or keep() ran or
    // the stage was continued (Start::Continue never deletes what it continues from).
    ~StagedOutput();
    StagedOutput(const StagedOutput&) = delete;
    StagedOutput& operator=(const StagedOutput&) = delete;

    std::filesystem::path partial(const std::string& name) const;
    // Replaces DIR/<name> by DIR/<name>.partial for every name.
    void commit();
    // Leaves the .partial folders in place (an interrupted run, to be resumed).
    void keep() { kept_ = true; }

private:
    std::filesystem::path outDir_;
    std::vector<std::string> names_;
    bool committed_ = false;
    bool kept_ = false;
    bool createdOutDir_ = false;  // removed again on failure when left empty
};

}  // namespace sabo
