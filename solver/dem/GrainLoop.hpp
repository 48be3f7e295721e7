#pragma once
// Runs f(i) for every grain index in [0, n), OpenMP-parallel (static schedule) once n is
// large enough to pay for a parallel region: a DEM sub-step on a handful of grains is a
// few microseconds, and waking the thread team for it cost us 20 ms per step on a loaded
// machine (perf: libgomp barrier). Each f(i) writes only grain i's outputs, so the result
// does not depend on the thread count.
#include <cstdint>

namespace sabo::solver::dem {

constexpr std::int64_t minParallelGrains = 512;

template <class F>
void forEachGrain(std::size_t n, F&& f) {
    const auto count = static_cast<std::int64_t>(n);
#pragma omp parallel for schedule(static) if (count >= minParallelGrains)
    for (std::int64_t i = 0; i < count; ++i) f(static_cast<std::size_t>(i));
}

}  // namespace sabo::solver::dem
