#pragma once
// The sub-step dt_c of the grains' soft-constraint wall stiffness K = SOFSCL m / dt_c^2
// (docs/physics.md 5; DemStepper). The DEM sub-step follows the SPH step down whenever that is
// shorter than the grains' critical step (on a terrain run it usually is). With dt_c = the
// sub-step, a sudden cut of the SPH step (a lone splash particle limiting the CFL step)
// multiplies the wall stiffness of every grain resting on the terrain by the square of the
// cut at unchanged overlap, and the grains of the pile are thrown out.
// LS-DYNA's soft constraint lets dt_c follow the solution step up but not down (Theory
// Manual, soft constraint penalty formulation). Our choice: dt_c follows the sub-step up at
// once and down by at most `decayPerStep` per advance. The contact period, 2 pi / omega
// = 2 pi h / (sqrt(SOFSCL) h / dt_c), is >= 20 sub-steps at SOFSCL 0.1, so K changes by at
// most 20% per period: slowly enough that a resting contact relaxes to its new, shallower
// equilibrium instead of being released. h <= dt_c keeps omega h <= sqrt(SOFSCL): stable.
// (The SPH walls keep dt_c = dt: V5's open tank relies on walls that stiffen with the step
// when a fast splash cuts it; with a decaying dt_c its grains are pushed out through a
// corner.)
#include <algorithm>

namespace sabo::solver::soft_constraint {

constexpr double decayPerStep = 0.005;

// dt_c for a sub-step h, from the previous dt_c (0: none yet).
inline double nextStep(double previous, double h) { return std::max(h, (1.0 - decayPerStep) * previous); }

}  // namespace sabo::solver::soft_constraint
