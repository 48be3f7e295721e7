#pragma once
// Distance along the flow path (chainage): where on the thalweg a point is, measured
// from the source head, by projecting the point onto the nearest segment.
#include "terrain/Geometry.hpp"

#include <vector>

namespace sabo::analysis {

class Thalweg {
public:
    // Throws std::invalid_argument for fewer than two distinct points.
    explicit Thalweg(std::vector<Vec2> line);

    double length() const { return cumulative_.back(); }
    struct Station {
        double chainage;  // m from the first vertex
        double offset;    // m, plan distance from the line
    };
    // Nearest point of the polyline (brute force over segments: thalwegs have few vertices).
    Station project(Vec2 p) const;
    // Plan position at a chainage (clamped to [0, length]).
    Vec2 at(double chainage) const;

private:
    std::vector<Vec2> line_;
    std::vector<double> cumulative_;  // chainage of each vertex
};

}  // namespace sabo::analysis
