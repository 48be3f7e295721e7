#pragma once
// Outflow boundary: where material leaves the model (a terrain run's flow running off the
// edge of the mapped area, a generic case's block sliding off its plate). SPH particles
// and DEM grains found outside it are removed from the run (Solver, DemStepper: the arrays
// are compacted, so they no longer cost anything) and their mass, volume and number are
// added to an OutflowTally, so that released = in the model + outflow, exactly, per phase.
// Without it they fall for ever beside the terrain (nothing is under them), ever faster,
// and cut the step until the run diverges.
//
// The rule (any that is set): a point is out when
//   - footprint: its plan position (x, y) is not over the footprint (PlanFootprint: the
//     union of a surface's triangles seen from above; a terrain case: the terrain mesh,
//     i.e. the DEM's valid area), or
//   - box: it is outside the axis-aligned box [lo, hi] (2D runs: y not tested), or
//   - floor: it is lower (z) than `floorZ` (a safety net: terrain cases take the lowest
//     terrain point minus a margin, simulate.outflow_depth; material there has gone through
//     the bed or off the model some other way).
// The test reads the position alone, so removals are the same for any thread count and
// in a resumed run.
#include <cstdint>
#include <limits>
#include <optional>
#include <string_view>
#include <vector>

#include "solver/boundary/PlanFootprint.hpp"
#include "solver/core/Vec3.hpp"

namespace sabo::solver {

struct OutflowBoundary {
    std::optional<PlanFootprint> footprint;
    struct Box {
        Vec3 lo, hi;
        bool testY = true;  // false in 2D (x-z) runs
    };
    std::optional<Box> box;
    double floorZ = -std::numeric_limits<double>::infinity();  // m

    bool active() const { return footprint || box || floorZ > -std::numeric_limits<double>::infinity(); }
    // A non-finite position is not outflow: the run's divergence check must see it.
    bool outside(const Vec3& x) const { return x.allFinite() && (x.z() < floorZ || outsidePlan(x)); }
    // Out by the floor alone (over the footprint and inside the box, but below floorZ): it
    // went through the walls rather than over the model's edge, a leak worth a warning.
    bool belowFloorOnly(const Vec3& x) const { return x.allFinite() && x.z() < floorZ && !outsidePlan(x); }
    // Outside the box or off the footprint (the floor not tested).
    bool outsidePlan(const Vec3& x) const {
        if (box && (x.x() < box->lo.x() || x.x() > box->hi.x() || x.z() < box->lo.z() || x.z() > box->hi.z() ||
                    (box->testY && (x.y() < box->lo.y() || x.y() > box->hi.y()))))
            return true;
        return footprint && !footprint->contains(x.x(), x.y());
    }
};

// Nothing may start outside the boundary (it would be outflow at once): throws
// sabo::InputError naming `what`, the first such point's id and position, and `remedy`.
void requireInside(const OutflowBoundary& b, const std::vector<Vec3>& x, const std::vector<std::int64_t>& id,
                   std::string_view what, std::string_view remedy);

// Logs (once per process and phase) a removal by the floor alone (belowFloorOnly).
void warnIfBelowFloor(const OutflowBoundary& b, const Vec3& x, std::int64_t id, const char* what);

// What has left through the outflow boundary so far, one phase (carried in checkpoints).
struct OutflowTally {
    double mass = 0.0;    // kg (2D: per metre of depth)
    double volume = 0.0;  // m^3: SPH m / rho0 of its material (its liquid volume); grains their solid volume
    std::int64_t count = 0;
    void add(double m, double v) {
        mass += m;
        volume += v;
        ++count;
    }
};

}  // namespace sabo::solver
