#pragma once
// Shared helpers for the test executables: fixture paths and scratch folders.
#include <filesystem>
#include <random>
#include <string>

namespace sabo::test {

inline std::filesystem::path sourceDir() { return SABO_SOURCE_DIR; }
inline std::filesystem::path pipelineExe() { return SABO_PIPELINE_EXE; }

// A fresh, empty scratch folder under the system temp dir, removed on destruction.
class ScratchDir {
public:
    explicit ScratchDir(const std::string& tag) {
        std::random_device rd;
        path_ = std::filesystem::temp_directory_path() /
                ("sabo-test-" + tag + "-" + std::to_string(rd()));
        std::filesystem::remove_all(path_);
        std::filesystem::create_directories(path_);
    }
    ~ScratchDir() {
        std::error_code ec;
        std::filesystem::remove_all(path_, ec);
    }
    ScratchDir(const ScratchDir&) = delete;
    ScratchDir& operator=(const ScratchDir&) = delete;
    const std::filesystem::path& path() const { return path_; }
    std::filesystem::path operator/(const std::string& name) const { return path_ / name; }

private:
    std::filesystem::path path_;
};

}  // namespace sabo::test
