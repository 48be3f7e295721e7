#include "pipeline/measures/FrontTracker.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace sabo::analysis {

double frontChainage(const Thalweg& thalweg, const std::vector<Vec2>& positions, const FrontOptions& o) {
    std::vector<double> s;
    s.reserve(positions.size());
    for (Vec2 p : positions) {
        const auto st = thalweg.project(p);
        if (st.offset <= o.maxOffset) s.push_back(st.chainage);
    }
    if (s.empty()) return NAN;
    // The k-th largest, k = floor(leadFraction * n): k particles may lie ahead.
    const auto k = static_cast<std::size_t>(std::floor(o.leadFraction * static_cast<double>(s.size())));
    const auto nth = s.end() - 1 - static_cast<std::ptrdiff_t>(std::min(k, s.size() - 1));
    std::nth_element(s.begin(), nth, s.end());
    return *nth;
}

std::vector<FrontSample> frontHistory(const std::vector<double>& times, const std::vector<double>& chainages) {
    if (times.size() != chainages.size()) throw std::invalid_argument("frontHistory: times and chainages differ in length");
    for (std::size_t i = 1; i < times.size(); ++i)
        if (!(times[i] > times[i - 1])) throw std::invalid_argument("frontHistory: times must increase strictly");
    const std::size_t n = times.size();
    std::vector<FrontSample> out(n);
    for (std::size_t i = 0; i < n; ++i) {
        const std::size_t a = i == 0 ? 0 : i - 1, b = i + 1 == n ? i : i + 1;
        out[i] = {times[i], chainages[i], b > a ? (chainages[b] - chainages[a]) / (times[b] - times[a]) : NAN};
    }
    return out;
}

Peak peakOf(const std::vector<double>& times, const std::vector<double>& values) {
    if (times.size() != values.size()) throw std::invalid_argument("peakOf: times and values differ in length");
    Peak p{NAN, NAN, 0};
    for (std::size_t i = 0; i < values.size(); ++i)
        if (!std::isnan(values[i]) && (std::isnan(p.value) || values[i] > p.value)) p = {values[i], times[i], i};
    return p;
}

}  // namespace sabo::analysis
