#pragma once
// Wall-clock timing of stage steps for progress lines and summary.json.
#include <chrono>

namespace sabo {

class Stopwatch {
public:
    double seconds() const {
        return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    }
    // Seconds since the last lap (or construction), and restarts the lap.
    double lap() {
        const auto now = std::chrono::steady_clock::now();
        const double s = std::chrono::duration<double>(now - lapStart_).count();
        lapStart_ = now;
        return s;
    }

private:
    std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
    std::chrono::steady_clock::time_point lapStart_ = start_;
};

}  // namespace sabo
