#pragma once
// Dam-break fronts for the validation tests that run case files (V2, V5): the reference
// curves Z(T) of data/validation/, the front of a run's snapshots, and the RMS of the
// relative front error (docs/validation.md V2).
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fmt/format.h>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "TestSupport.hpp"
#include "solver/io/Snapshot.hpp"

namespace sabo::test {

struct Curve {
    std::vector<double> T, Z;
};

// Reads a "T,Z" CSV with '#' comments and a header line (path relative to the repository).
inline Curve readCurve(const std::string& relPath) {
    const auto path = sourceDir() / relPath;
    std::ifstream in(path);
    if (!in) throw std::runtime_error("cannot open " + path.string());
    Curve c;
    std::string line;
    while (std::getline(in, line)) {
        if (line.empty() || line[0] == '#' || line[0] == 'T') continue;
        std::istringstream ss(line);
        double t, z;
        char comma;
        if (ss >> t >> comma >> z) c.T.push_back(t), c.Z.push_back(z);
    }
    return c;
}

// Linear interpolation of y(x) at `at` (x increasing), clamped to the ends.
inline double interpolate(const std::vector<double>& x, const std::vector<double>& y, double at) {
    if (at <= x.front()) return y.front();
    for (std::size_t k = 1; k < x.size(); ++k)
        if (at <= x[k]) return y[k - 1] + (y[k] - y[k - 1]) * (at - x[k - 1]) / (x[k] - x[k - 1]);
    return y.back();
}

// The surge front of each snapshot of a run: the furthest particle's edge, (x_max + L0/2)/a,
// against T = t sqrt(2 g / a).
inline Curve frontOf(const std::vector<solver::io::Snapshot>& snaps, double a, double L0) {
    Curve f;
    for (const auto& s : snaps) {
        double xmax = -1e300;
        for (const auto& x : s.particles.x) xmax = std::max(xmax, x.x());
        f.T.push_back(s.time * std::sqrt(2.0 * 9.81 / a));
        f.Z.push_back((xmax + 0.5 * L0) / a);
    }
    return f;
}

// RMS of the relative front error (Z_run - Z_ref)/Z_ref over the reference points with
// T <= tMax; the run's front is interpolated linearly between its snapshots.
inline double frontRmsError(const Curve& run, const Curve& ref, double tMax) {
    double sum = 0;
    int n = 0;
    for (std::size_t k = 0; k < ref.T.size(); ++k) {
        if (ref.T[k] > tMax) continue;
        if (run.T.empty() || run.T.back() < ref.T[k])
            throw std::runtime_error(fmt::format("frontRmsError: the run ended before T = {}", ref.T[k]));
        const double e = (interpolate(run.T, run.Z, ref.T[k]) - ref.Z[k]) / ref.Z[k];
        sum += e * e;
        ++n;
    }
    return std::sqrt(sum / n);
}

}  // namespace sabo::test
