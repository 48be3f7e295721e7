#include "pipeline/simulate/SimulateProgress.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include <fmt/format.h>
#include <spdlog/spdlog.h>

namespace sabo {

namespace {
std::string clock(double seconds) {
    if (!std::isfinite(seconds) || seconds < 0) return "--:--";
    const long s = std::lround(seconds);
    return fmt::format("{}:{:02d}:{:02d}", s / 3600, (s / 60) % 60, s % 60);
}
}  // namespace

SimulateProgress::SimulateProgress(double startTime, double endTime, std::int64_t startStep, bool terminal,
                                   double logSeconds)
    : t0_(startTime), tEnd_(endTime), step0_(startStep), terminal_(terminal), logSeconds_(logSeconds),
      start_(Clock::now()), last_(start_) {}

double SimulateProgress::elapsedSeconds() const {
    return std::chrono::duration<double>(Clock::now() - start_).count();
}

double SimulateProgress::stepsPerSecond(std::int64_t step) const {
    const double e = elapsedSeconds();
    return e > 0 ? double(step - step0_) / e : 0.0;
}

void SimulateProgress::update(double time, std::int64_t step) {
    const auto now = Clock::now();
    const double since = std::chrono::duration<double>(now - last_).count();
    if (since < (terminal_ ? 0.2 : logSeconds_)) return;
    last_ = now;
    print(time, step, false);
}

void SimulateProgress::finish(double time, std::int64_t step) {
    if (terminal_) print(time, step, true);
}

void SimulateProgress::print(double time, std::int64_t step, bool final) {
    const double elapsed = elapsedSeconds();
    const double rate = elapsed > 0 ? (time - t0_) / elapsed : 0.0;  // simulated s per wall s
    const double eta = rate > 0 ? std::max(0.0, tEnd_ - time) / rate : NAN;
    const std::string line =
        fmt::format("t = {:.4g} / {:.4g} s  {:5.1f}%  step {}  {:.0f} steps/s  ETA {}", time, tEnd_,
                    100.0 * std::min(1.0, time / tEnd_), step, stepsPerSecond(step), clock(eta));
    if (terminal_) {
        std::fprintf(stderr, "\r%s\033[K%s", line.c_str(), final ? "\n" : "");
        std::fflush(stderr);
        lineOpen_ = !final;
    } else {
        spdlog::info("  {}", line);
    }
}

}  // namespace sabo
