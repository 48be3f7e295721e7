#include "pipeline/measures/Thalweg.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace sabo::analysis {

Thalweg::Thalweg(std::vector<Vec2> line) {
    for (Vec2 p : line)
        if (line_.empty() || norm(p - line_.back()) > 0) line_.push_back(p);
    if (line_.size() < 2) throw std::invalid_argument("thalweg: needs at least two distinct points");
    cumulative_.push_back(0);
    for (std::size_t i = 1; i < line_.size(); ++i) cumulative_.push_back(cumulative_.back() + norm(line_[i] - line_[i - 1]));
}

Thalweg::Station Thalweg::project(Vec2 p) const {
    Station best{0, std::numeric_limits<double>::infinity()};
    for (std::size_t i = 1; i < line_.size(); ++i) {
        const Vec2 a = line_[i - 1], ab = line_[i] - a;
        const double len = norm(ab);
        const double t = std::clamp(dot(p - a, ab) / (len * len), 0.0, 1.0);
        const double d = norm(p - (a + t * ab));
        if (d < best.offset) best = {cumulative_[i - 1] + t * len, d};
    }
    return best;
}

Vec2 Thalweg::at(double chainage) const {
    const double s = std::clamp(chainage, 0.0, length());
    const auto it = std::upper_bound(cumulative_.begin(), cumulative_.end(), s);
    const std::size_t i = std::min<std::size_t>(std::max<std::ptrdiff_t>(it - cumulative_.begin(), 1), line_.size() - 1);
    const double seg = cumulative_[i] - cumulative_[i - 1];
    return line_[i - 1] + ((s - cumulative_[i - 1]) / seg) * (line_[i] - line_[i - 1]);
}

}  // namespace sabo::analysis
