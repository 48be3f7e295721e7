#pragma once
// Invariants of the solver's parameter structs, checked where a solver object takes them
// (Solver, DemStepper, CoupledSolver, the grain fills). A case file's values are checked
// before that, against their declarations (pipeline/ParamGroup.hpp: key, range, rules),
// so these fire only for parameters built in code (tests, benchmarks). They name the
// condition as written: SABO_EXPECT(where, cfl > 0.0 && cfl <= 0.5, cfl) throws
// sabo::InputError "<where>: expected cfl > 0.0 && cfl <= 0.5 (got 0.7)".
#include <string>

#include "core/Error.hpp"

namespace sabo::solver::detail {

[[noreturn]] void invariantFailed(const std::string& where, const char* condition, double value);

}  // namespace sabo::solver::detail

#define SABO_EXPECT(where, condition, value)                                                     \
    do {                                                                                         \
        if (!(condition)) ::sabo::solver::detail::invariantFailed((where), #condition, (value)); \
    } while (false)
