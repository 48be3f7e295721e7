#pragma once
// Runs f(i) for every grain index in [0, n), OpenMP-parallel once n is large enough to
// pay for a parallel region: a DEM sub-step on a handful of grains is short, and waking the
// thread team for it (a libgomp barrier, on a loaded machine a wait for a descheduled
// thread) costs far more. Chunks are handed out dynamically: the work per index is very
// uneven on a terrain run (only the grains under the slurry, and the fluid particles over
// the grains, sample anything), and a static split leaves one thread waiting. Each f(i)
// writes only index i's outputs, so the result depends neither on the thread count nor on
// the schedule.
#include <cstdint>

namespace sabo::solver::dem {

constexpr std::int64_t minParallelGrains = 512;

template <class F>
void forEachGrain(std::size_t n, F&& f) {
    const auto count = static_cast<std::int64_t>(n);
#pragma omp parallel for schedule(dynamic, 64) if (count >= minParallelGrains)
    for (std::int64_t i = 0; i < count; ++i) f(static_cast<std::size_t>(i));
}

}  // namespace sabo::solver::dem
