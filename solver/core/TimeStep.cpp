#include "solver/core/TimeStep.hpp"

#include <cmath>
#include <limits>

namespace sabo::solver {

std::string_view toString(StepCriterion c) {
    switch (c) {
        case StepCriterion::Cfl: return "cfl";
        case StepCriterion::Force: return "force";
        case StepCriterion::Viscous: return "viscous";
        case StepCriterion::Contact: return "contact";
        case StepCriterion::Maximum: return "dt_max";
    }
    return "?";
}

StepLimit chooseTimeStep(const StepInputs& in) {
    constexpr double inf = std::numeric_limits<double>::infinity();
    StepLimit best{in.cfl * in.h / (in.cMax + in.vMax), StepCriterion::Cfl};
    auto consider = [&](double dt, StepCriterion c) {
        if (dt < best.dt) best = {dt, c};
    };
    consider(in.aMax > 0.0 ? 0.25 * std::sqrt(in.h / in.aMax) : inf, StepCriterion::Force);
    consider(in.nuMax > 0.0 ? 0.125 * in.h * in.h / in.nuMax : inf, StepCriterion::Viscous);
    consider(in.dtContact, StepCriterion::Contact);
    consider(in.dtMax, StepCriterion::Maximum);
    return best;
}

}  // namespace sabo::solver
