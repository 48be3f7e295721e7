#pragma once
// The flow head along the thalweg: its chainage at each snapshot and its velocity.
// The front is the chainage that only `leadFraction` of the flowing particles exceed
// (a high quantile rather than the single farthest particle, which may be a splash).
#include "pipeline/measures/Thalweg.hpp"

#include <vector>

namespace sabo::analysis {

struct FrontOptions {
    double leadFraction = 0.002;  // share of particles allowed ahead of the front
    double maxOffset = 1e30;      // m: particles farther than this from the thalweg are ignored
};

// Chainage of the front among the given plan positions (m); NaN when none qualifies.
double frontChainage(const Thalweg& thalweg, const std::vector<Vec2>& positions, const FrontOptions& o = {});

struct FrontSample {
    double time;      // s
    double chainage;  // m
    double velocity;  // m/s, d chainage / dt
};

// Velocities by central differences (one-sided at the ends) of the front chainage;
// times must increase strictly. Samples with NaN chainage get NaN velocity.
std::vector<FrontSample> frontHistory(const std::vector<double>& times, const std::vector<double>& chainages);

struct Peak {
    double value = 0;  // the largest value (NaN when there is none)
    double time = 0;   // s, when it happens
    std::size_t index = 0;
};
Peak peakOf(const std::vector<double>& times, const std::vector<double>& values);

}  // namespace sabo::analysis
