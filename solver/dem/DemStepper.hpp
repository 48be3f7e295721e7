#pragma once
// Advances DEM grains (docs/physics.md sections 3 and 5) by a given time, sub-cycling with
// kick-drift-kick leapfrog steps of at most step_fraction x the shortest contact duration,
// so the grains can ride inside one (longer) SPH step:
//
//   DemStepper dem(params, {gravel});
//   dem.grains().add(x, v, radius, density, 0);
//   dem.addWalls(openBox(lo, hi, 3));
//   dem.initialize();
//   dem.advance(dtSph);                 // as many sub-steps as t_c demands
//   dem.advance(dtSph, 10);             // or a fixed count
//
// Grain-grain pairs come from Verlet lists with a skin, built on a cell grid and rebuilt
// when a grain has moved half the skin; walls from the binned surfaces (WallSet.hpp); the
// contact laws live in GrainContact.hpp. The force pass is gather-style (each grain sums its own contacts in the grid's stable order, and keeps its
// own copy of every tangential spring), so results are bit-identical for any thread count.
// External forces (drag, buoyancy) go into grains().fExt before advance().
#include <string>
#include <vector>

#include "solver/boundary/Outflow.hpp"
#include "solver/dem/ContactHistory.hpp"
#include "solver/dem/DemParams.hpp"
#include "solver/dem/Grains.hpp"
#include "solver/neighbors/CellGrid.hpp"
#include "solver/walls/CandidateLists.hpp"
#include "solver/walls/WallSet.hpp"

namespace sabo::solver::dem {

// What the stepper carries between advances besides the grain arrays (checkpoints: with
// the grains restored, resume() continues bit-identically).
struct DemState {
    double time = 0.0;
    std::int64_t substeps = 0, rebuilds = 0;
    bool forcesValid = false;
    std::vector<Vec3> xAtBuild;                             // positions at the last list build
    std::vector<std::uint32_t> neighbourStart, neighbours;  // the Verlet lists (CSR)
    std::vector<Vec3> partForce;                            // N, mean over the last advance
    ContactHistory::Rows history;
    // s, the wall contact's soft-constraint sub-step dt_c (SoftConstraintStep.hpp); 0
    // before the first advance.
    double contactSubstep = 0.0;
    // The grains that left through the outflow boundary (removeOutside).
    OutflowTally outflow;
    // The run's scales, fixed at initialize() and kept when grains leave (so that a resumed
    // run, whose initialize() sees only the grains left, continues with the same ones):
    // the largest radius (skin, wall bins) and the contact duration (sub-step); 0: unknown
    // (an older checkpoint), the resumed grains' own.
    double radiusScale = 0.0, contactDuration = 0.0;
};

class DemStepper {
public:
    // Validates params and materials (throws sabo::InputError).
    DemStepper(DemParams params, std::vector<GrainMaterial> materials);

    Grains& grains() { return grains_; }
    const Grains& grains() const { return grains_; }
    const DemParams& params() const { return params_; }
    const std::vector<GrainMaterial>& materials() const { return materials_; }

    // Adds rigid walls; returns the global index of their first part. Call before initialize().
    int addWalls(TriangleSurface surface, const std::string& where = "walls");
    const std::vector<std::string>& partNames() const { return walls_.partNames(); }
    // Mean force of the grains on each part over the last advance(), N.
    const std::vector<Vec3>& partForces() const { return partForce_; }

    // Checks the grains (radius, mass, material), builds walls and neighbour grid.
    void initialize();
    // After initialize(): the grains no longer touch wall part `part` (a gate lifted at
    // once, docs/validation.md V10); its springs lapse with the contacts. Between advances.
    void liftPart(int part);
    bool lifted(int part) const { return partLifted_.at(std::size_t(part)) != 0; }
    // After initialize(): takes in grains appended to grains() since (an inflow, a pour).
    // They start with no contact history; no grain may be larger than the largest at
    // initialize() (the walls are binned for that radius).
    void admitNewGrains();

    // Shortest undamped contact duration any contact can have (a bound over all pairs and
    // walls; the soft-constraint wall stiffness scales with dt_c >= the sub-step and is
    // stable at any shorter one),
    // and the largest stable sub-step step_fraction x t_c, s.
    double contactDuration() const { return contactDuration_; }
    double criticalStep() const { return params_.step_fraction * contactDuration_; }

    // Advances by dt in `substeps` equal steps (0: as many as criticalStep() requires).
    // Returns the number of sub-steps taken.
    int advance(double dt, int substeps = 0);

    double time() const { return time_; }
    std::int64_t substepCount() const { return substeps_; }
    std::int64_t rebuildCount() const { return rebuilds_; }
    const ContactHistory& history() const { return history_; }

    // Removes the grains outside `boundary` (OutflowBoundary::outside of the centre) and adds
    // them to outflow(); the arrays, contact springs, Verlet and wall-candidate lists are
    // compacted alike (the other grains' sums keep their order: their motion does not change
    // by the removal). Call between advances. Returns how many left.
    std::size_t removeOutside(const OutflowBoundary& boundary);
    const OutflowTally& outflow() const { return outflow_; }
    // The largest radius at initialize() (DemState::radiusScale), m.
    double radiusScale() const { return rMax_; }

    DemState state() const;
    // After initialize() on the checkpointed grains: restores lists, springs and counters.
    void resume(const DemState& state);

private:
    void checkGrains(std::size_t from) const;
    void setScales(double rMax);  // the largest radius: skin, wall bins
    void rebuildNeighboursIfNeeded(double moved2);  // moved2: largest squared displacement since the build
    void computeForces(double h);
    bool contactPass(double h);  // false if a history row overflowed
    void kick(double h);
    double kickDrift(double kickH, double h);  // returns the largest squared move since the build
    double wallStiffness(std::size_t wall, int triangle, std::size_t i) const;  // soft part at contactSubstep_
    // omega^2 bounds of the grain-grain contacts (every possible pair) and of the grain-wall
    // contacts (the triangles in reach, from the candidate lists); contactDuration_ from both.
    double grainOmega2() const;
    double wallOmega2() const;
    void updateContactDuration();

    DemParams params_;
    std::vector<GrainMaterial> materials_;
    std::vector<double> bulk_;  // per material
    Grains grains_;
    WallSet walls_;
    std::vector<Vec3> partForce_, partImpulse_;
    std::vector<char> partLifted_;  // per part: liftPart'ed
    std::vector<DemParams::PartFriction> partFriction_;  // per part: the grains' mu and mu_r on it

    CellGrid grid_;
    std::vector<std::uint32_t> neighbourStart_, neighbours_;  // Verlet lists (CSR), rebuilt with the grid
    std::vector<Vec3> xAtBuild_;
    // Per wall, the triangles that may be a part's hit within R_i of grain i while it stays
    // within skin/2 of xAtBuild_ (RigidSurface::candidatesNear), made with the Verlet lists: the contact pass
    // then tests a few triangles per grain and sub-step instead of its bin's (a terrain bin
    // holds tens), with the same hits (RigidSurface's contract: they depend on the position
    // alone). The walls are binned for R_max + skin/2 so that the lists can be made.
    std::vector<CandidateLists> wallCandidates_;
    bool wallCandidatesValid_ = false;
    void buildWallCandidates();
    std::vector<Vec3> vNow_, wNow_;  // velocities predicted at the force time (GrainContact.hpp)
    double rMax_ = 0.0, skin_ = 0.0, wallQuery_ = 0.0;
    std::size_t admitted_ = 0;  // grains known to the history and wall-hit buffers
    ContactHistory history_;

    static constexpr int maxWallHits = 16;  // per grain per pass
    std::vector<int> wallHitPart_;
    std::vector<Vec3> wallHitForce_;

    double contactDuration_ = 0.0, time_ = 0.0, contactSubstep_ = 0.0;
    double grainOmega2_ = 0.0;  // at initialize / admitNewGrains
    std::int64_t substeps_ = 0, rebuilds_ = 0;
    bool ready_ = false, forcesValid_ = false;
    OutflowTally outflow_;
    std::vector<std::uint32_t> keep_, newIndex_;  // removeOutside's scratch
};

}  // namespace sabo::solver::dem
