#include "pipeline/measures/Erosion.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <stdexcept>

namespace sabo::analysis {

std::optional<double> surfaceElevation(const Spheres& s, Vec2 at, double radius, std::size_t topCount) {
    std::vector<double> tops;
    for (std::size_t i = 0; i < s.centre.size(); ++i) {
        const auto& c = s.centre[i];
        if (std::hypot(c[0] - at.x, c[1] - at.y) <= radius)
            tops.push_back(c[2] + (i < s.radius.size() ? s.radius[i] : 0.0));
    }
    if (tops.empty()) return std::nullopt;
    const std::size_t k = std::min(std::max<std::size_t>(topCount, 1), tops.size());
    std::partial_sort(tops.begin(), tops.begin() + static_cast<std::ptrdiff_t>(k), tops.end(), std::greater<>());
    double sum = 0;
    for (std::size_t i = 0; i < k; ++i) sum += tops[i];
    return sum / static_cast<double>(k);
}

MonitorSample monitorSample(double time, const Spheres& grains, const Spheres& slurry, Vec2 at, double radius,
                            double initialBed, double groundBelow) {
    MonitorSample m;
    m.time = time;
    m.bed = surfaceElevation(grains, at, radius);
    m.flowTop = surfaceElevation(slurry, at, radius);
    const double bed = m.bed.value_or(groundBelow);
    m.erosionDepth = initialBed - bed;
    m.flowDepth = m.flowTop ? std::max(0.0, *m.flowTop - bed) : 0.0;
    return m;
}

std::optional<double> stabilisationTime(const std::vector<double>& times, const std::vector<double>& values,
                                        double tolerance) {
    if (times.size() != values.size()) throw std::invalid_argument("stabilisationTime: times and values differ in length");
    if (values.size() < 2) return std::nullopt;
    std::size_t first = values.size() - 1;
    while (first > 0 && std::abs(values[first - 1] - values.back()) <= tolerance) --first;
    if (first == values.size() - 1) return std::nullopt;
    return times[first];
}

}  // namespace sabo::analysis
