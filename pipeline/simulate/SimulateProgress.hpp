#pragma once
// The run's progress report: on a terminal one live line on stderr, rewritten at most
// five times a second ("t = 0.1234 / 1 s  12.3%  step 4567  812 steps/s  ETA 0:01:23");
// otherwise (a log file, CI) an info line every `logSeconds` of wall time.
#include <chrono>
#include <cstdint>

namespace sabo {

class SimulateProgress {
public:
    SimulateProgress(double startTime, double endTime, std::int64_t startStep, bool terminal, double logSeconds = 10.0);
    void update(double time, std::int64_t step);  // cheap when nothing is due
    // Ends the live line (before other messages or at the end).
    void finish(double time, std::int64_t step);
    double stepsPerSecond(std::int64_t step) const;  // this process's steps over its wall time
    double elapsedSeconds() const;

private:
    void print(double time, std::int64_t step, bool final);
    using Clock = std::chrono::steady_clock;
    double t0_, tEnd_;
    std::int64_t step0_;
    bool terminal_, lineOpen_ = false;
    double logSeconds_;
    Clock::time_point start_, last_;
};

}  // namespace sabo
