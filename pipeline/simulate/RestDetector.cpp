#include "pipeline/simulate/RestDetector.hpp"

#include <cmath>
#include <stdexcept>

namespace sabo {

double RestDetector::movingFraction(const solver::Particles& p, const solver::dem::Grains& g) const {
    const double v2 = rule_.speed * rule_.speed;
    double moving = 0, total = 0;  // serial: a fixed summation order
    for (std::size_t i = 0; i < p.size(); ++i) {
        total += p.m[i];
        if (p.v[i].squaredNorm() > v2) moving += p.m[i];
    }
    for (std::size_t k = 0; k < g.size(); ++k) {
        total += g.m[k];
        if (g.v[k].squaredNorm() > v2) moving += g.m[k];
    }
    return total > 0 ? moving / total : 0.0;
}

bool RestDetector::update(double time, double movingFraction) {
    if (!(movingFraction < rule_.massFraction)) {  // NaN counts as moving
        since_.reset();
        return false;
    }
    if (!since_) since_ = time;
    return time - *since_ >= rule_.duration;
}

std::vector<double> RestDetector::state() const { return {since_ ? 1.0 : 0.0, since_.value_or(0.0)}; }

void RestDetector::restore(const std::vector<double>& s) {
    if (s.size() != 2) throw std::runtime_error("checkpoint: the rest detector's state has the wrong size");
    since_.reset();
    if (s[0] != 0.0) since_ = s[1];
}

}  // namespace sabo
