#pragma once
// a b + c rounded once where the CPU has FMA, else twice: for sums whose rounding must not
// depend on how the compiler chooses to contract (or, under its FMA-chain tuning for Zen,
// split) a multiply-add in a given loop.
#include <cmath>

namespace sabo::solver {

inline double mulAdd(double a, double b, double c) {
#if defined(__FMA__)
    return std::fma(a, b, c);
#else
    return a * b + c;
#endif
}

}  // namespace sabo::solver
