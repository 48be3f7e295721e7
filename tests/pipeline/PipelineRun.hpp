#pragma once
// Runs the `pipeline` executable from a test: start() forks it with stdout and stderr in a
// log file, finish() waits (killing it past a deadline, so a stalled run fails instead of
// hanging the suite), simulate() is `pipeline simulate --case FILE --out DIR --threads 1`.
#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <fcntl.h>
#include <filesystem>
#include <fstream>
#include <signal.h>
#include <sstream>
#include <string>
#include <sys/wait.h>
#include <thread>
#include <unistd.h>
#include <vector>

#include <fmt/format.h>

#include "TestSupport.hpp"
#include "solver/io/GrainSnapshot.hpp"
#include "solver/io/Snapshot.hpp"

namespace sabo::test::run {

namespace fs = std::filesystem;

inline std::string readText(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
}


// The environment variable `name`, or `fallback` when unset (report runs set them).
inline std::string env(const char* name, const std::string& fallback) {
    const char* v = std::getenv(name);
    return v ? std::string(v) : fallback;
}

// The q quantile of v (nearest rank).
inline double quantile(std::vector<double> v, double q) {
    std::sort(v.begin(), v.end());
    return v[std::size_t(q * double(v.size() - 1) + 0.5)];
}

// Every snapshot OUT/simulate/snapshots/<prefix>_NNNNNN.h5 of a `pipeline simulate` output
// (simulateDir = OUT/simulate), in time order, each read by `read`.
template <class Read>
auto snapshotSeries(const fs::path& simulateDir, const char* prefix, Read read) {
    std::vector<decltype(read(fs::path{}))> snaps;
    for (int k = 0;; ++k) {
        const fs::path f = simulateDir / "snapshots" / fmt::format("{}_{:06d}.h5", prefix, k);
        if (!fs::exists(f)) break;
        snaps.push_back(read(f));
    }
    return snaps;
}
inline std::vector<solver::io::Snapshot> particleSnapshots(const fs::path& simulateDir) {
    return snapshotSeries(simulateDir, "particles", [](const fs::path& f) { return solver::io::readSnapshot(f); });
}
inline std::vector<solver::io::GrainSnapshot> grainSnapshots(const fs::path& simulateDir) {
    return snapshotSeries(simulateDir, "grains", [](const fs::path& f) { return solver::io::readGrainSnapshot(f); });
}

struct Run {
    int exitCode = -1;
    std::string log;
};

// Starts the pipeline with `args` (stdout and stderr to `log`); returns the child's pid.
inline pid_t start(const std::vector<std::string>& args, const fs::path& log) {
    const pid_t pid = fork();
    if (pid == 0) {
        const int fd = open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
        dup2(fd, 1);
        dup2(fd, 2);
        std::vector<std::string> all = {test::pipelineExe().string()};
        all.insert(all.end(), args.begin(), args.end());
        std::vector<char*> argv;
        for (auto& a : all) argv.push_back(a.data());
        argv.push_back(nullptr);
        execv(argv[0], argv.data());
        _exit(127);
    }
    return pid;
}

// Starts `/bin/sh -c command` (stdout and stderr to `log`), e.g. to run the pipeline under
// resource limits; returns the child's pid.
inline pid_t startShell(const std::string& command, const fs::path& log) {
    const pid_t pid = fork();
    if (pid == 0) {
        const int fd = open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
        dup2(fd, 1);
        dup2(fd, 2);
        execl("/bin/sh", "sh", "-c", command.c_str(), static_cast<char*>(nullptr));
        _exit(127);
    }
    return pid;
}

// Waits for the child; one that runs past the deadline (a stalled time step) is killed
// and reported as exit code -1, so a broken solver fails the test instead of hanging it.
inline Run finish(pid_t pid, const fs::path& log, int deadlineSeconds = 120) {
    int status = 0;
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(deadlineSeconds);
    while (waitpid(pid, &status, WNOHANG) == 0) {
        if (std::chrono::steady_clock::now() > deadline) {
            kill(pid, SIGKILL);
            waitpid(pid, &status, 0);
            return {-1, readText(log) + "\n(killed after " + std::to_string(deadlineSeconds) + " s)"};
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, readText(log)};
}

inline Run simulate(const fs::path& file, const fs::path& out, std::vector<std::string> extra) {
    std::vector<std::string> args = {"simulate", "--case", file.string(), "--out", out.string(), "--threads", "1"};
    args.insert(args.end(), extra.begin(), extra.end());
    const fs::path log = out.string() + ".log";
    return finish(start(args, log), log);
}

}  // namespace sabo::test::run
