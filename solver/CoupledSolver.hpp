#pragma once
// The SPH-DEM coupled run with rigid walls (docs/physics.md sections 3-5). The SPH Solver's
// criteria choose the time step; each step (leapfrogStep, Step.hpp, lists the stages), once
// the fluid is at the new positions and has met the walls, the grains
//   1. advance over the same dt (advanceGrains: DemStepper sub-cycles at <= t_c/20) under
//      the coupling forces of the previous evaluation, touching each other and the same
//      rigid walls as the fluid (per-part reactions kept apart from the fluid's), and those
//      outside the outflow boundary leave (removeGrainOutflow);
//   2. sample the fluid at their new positions (FluidAtGrains: porosity, fluid velocity,
//      pressure gradient, with the coupling kernel of smoothing length h_c), over the
//      grain-fluid pairs found once (KernelPairs) for this and the reaction;
//   3. get drag + buoyancy (GrainFluidForces; held in Grains::fExt for the next advance), and
//      the fluid gets the equal and opposite reaction in its accelerations before its
//      closing half kick (2 and 3: grainFluidForces);
//   with the locally averaged model, before 2: the fluid's volume fraction at its particles
//   from the grains' new positions (updateFluidFraction), which the grains' porosity and the
//   next step's EOS read: the EOS's lags the fluid's drift by one step (v dt, a small
//   fraction of h_c), and a checkpoint carries it (Particles::eps), so a resume continues
//   bit for bit.
// With a constant dt the fluid receives exactly minus the grains' coupling impulse (half
// kick of this step + half kick of the next = one advance under fExt); with a varying dt
// they differ by (dt_n - dt_{n+1})/2 F per step.
// Step limit: the SPH criteria (the reaction is part of the accelerations the force
// criterion reads), plus 0.2 x the grains' drag relaxation time m / (dF_d/dv), since the
// drag is held constant over an advance; DEM contact stiffness only sets the sub-step.
// Both solvers are gather-style: bit-identical results for any thread count.
//
//   CoupledSolver run(std::move(sph), std::move(dem), coupling);
//   run.addWalls(openBox(lo, hi, 3));   // walls for the fluid and the grains
//   run.initialize();
//   while (run.time() < tEnd) run.step();
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "solver/Solver.hpp"
#include "solver/coupling/GrainFluidForces.hpp"
#include "solver/dem/DemStepper.hpp"

namespace sabo::solver {

// How the fluid sees the grains (docs/physics.md 4 and 4b).
//   DragBuoyancy: the fluid equations as without grains; the grains get drag and buoyancy, the
//     fluid their reaction (the slurry also fills the grains' volume).
//   LocallyAveraged: the fluid carries its volume fraction eps (FluidFraction.hpp): its density
//     is the apparent eps rho_f, the EOS reads the intrinsic one, a grain also gets V div s, and
//     a fluid particle seeded among grains carries eps times its mass (the slurry fills the
//     pores only). For h_c >= ~2 d and 0.5 <= eps <= 1.
enum class CouplingModel { DragBuoyancy, LocallyAveraged };

struct CouplingParams {
    CouplingModel model = CouplingModel::DragBuoyancy;
    // h_c, m, >= 0; 0: 1.5 x the largest grain diameter. The porosity sum counts the grain
    // itself, so a lone grain sees eps = 1 - d^3 / (6 h_c^3): h_c >= 1.5 d keeps eps >= 0.95.
    double smoothing_length = 0.0;
    coupling::GrainFluidParams forces;   // sphericity; drag, buoyancy, reaction switches
    coupling::SamplingParams sampling;   // porosity clip (of the grains' and the fluid's eps), pressure-gradient form
    // The coupling is evaluated afresh at most every refresh_steps steps, [1, 64], and as soon
    // as a fluid particle or a grain has moved refresh_distance x h_c, [0, 1], since the last
    // evaluation; in between the grains keep their forces and the fluid its reaction
    // (refreshDue says when else).
    int refresh_steps = 1;
    double refresh_distance = 0.05;
    void validate(const std::string& where = "coupling") const;
};

// Wall-clock seconds spent in each phase since construction (for benchmarks).
struct PhaseTimes {
    double sph = 0.0, dem = 0.0, coupling = 0.0;
};

class CoupledSolver {
public:
    // Throws sabo::InputError for bad params. The grains may be added later, before initialize().
    CoupledSolver(Solver sph, dem::DemStepper dem, CouplingParams params);

    Solver& sph() { return sph_; }
    const Solver& sph() const { return sph_; }
    dem::DemStepper& dem() { return dem_; }
    const dem::DemStepper& dem() const { return dem_; }
    const CouplingParams& params() const { return params_; }
    // The kernel of the coupling (h_c); valid after initialize().
    const Kernel& couplingKernel() const { return *kernel_; }

    // Adds walls to both the fluid and the grains (same part names, same order). Walls
    // added to one solver directly must also be added to the other before initialize().
    void addWalls(const TriangleSurface& surface, const std::string& where = "walls");
    const std::vector<std::string>& partNames() const { return sph_.partNames(); }
    // Force on each part: of the fluid at the last rate evaluation, of the grains averaged
    // over the last DEM advance, N.
    const std::vector<Vec3>& slurryPartForces() const { return sph_.partForces(); }
    const std::vector<Vec3>& debrisPartForces() const;

    // The outflow boundary of both phases (Outflow.hpp): the fluid's particles leave after
    // the drift (Solver::setOutflow), the grains after their advance, before the coupling
    // pairs are found. Set before initialize() / resume(); a grain starting outside throws.
    void setOutflow(std::shared_ptr<const OutflowBoundary> b);
    const OutflowTally& slurryOutflow() const { return sph_.outflow(); }
    const OutflowTally& debrisOutflow() const { return dem_.outflow(); }

    // Initializes both solvers and evaluates the coupling forces at t = 0.
    void initialize();
    // Continues from a checkpoint: fluid particles, grains and their states restored
    // (Solver::resume, DemStepper::initialize + resume done here), stepCap the value
    // stepCap() had when the checkpoint was written.
    void resume(const SolverState& sphState, const dem::DemState& demState, double stepCap);

    // One step of the fluid and the grains (leapfrogStep, Step.hpp).
    StepInfo step();
    double time() const { return sph_.time(); }
    std::int64_t stepCount() const { return sph_.stepCount(); }
    double stepCap() const { return stepCap_; }  // the drag limit on the next dt, s

    const coupling::FluidAtGrains& fluidAtGrains() const { return sampled_; }
    // Evaluations of the coupling so far (each step's, or fewer with refresh_steps > 1).
    std::int64_t couplingRefreshes() const { return refreshes_; }
    // The next step evaluates the coupling afresh, as a run resumed at this point does: call
    // after writing a checkpoint, so that a resumed run continues bit for bit.
    void refreshCouplingNextStep() { refreshNext_ = true; }
    const PhaseTimes& phaseTimes() const { return times_; }

private:
    template <class Grains>
    friend StepInfo leapfrogStep(Solver& fluid, Grains* grains);

    // Checks, DemStepper::initialize (and resume from `resumeFrom`), then the coupling kernel:
    // its default h_c reads the grains' radius scale, which outlives grains that leave.
    void prepare(const dem::DemState* resumeFrom);
    // The grains' stages of a step, in the order leapfrogStep runs them; none does anything
    // in a run that never had grains.
    bool hadGrains() const { return dem_.grains().size() > 0 || dem_.outflow().count > 0; }
    void advanceGrains(double dt);  // DEM sub-steps over dt, under the last coupling forces
    void removeGrainOutflow();      // the grains outside the outflow boundary leave
    // Samples the fluid at the grains; drag + buoyancy on them (Grains::fExt), the reaction
    // in the fluid's accelerations; the drag's step cap for the next dt.
    void grainFluidForces();
    // The locally averaged model: Particles::eps from the grains on grainGrid_ (built on their
    // current positions); 1 once every grain has left. Nothing with the other model.
    void updateFluidFraction();
    bool locallyAveraged() const { return params_.model == CouplingModel::LocallyAveraged; }
    double dragRelaxationCap() const;

    Solver sph_;
    dem::DemStepper dem_;
    CouplingParams params_;
    std::shared_ptr<const OutflowBoundary> outflow_;
    std::unique_ptr<Kernel> kernel_;
    CellGrid grainGrid_;
    coupling::KernelPairs pairs_;       // grain-fluid pairs of this step: sampling and reaction
    coupling::KernelPairs grainPairs_;  // grain-grain pairs of this step: porosity
    coupling::FluidAtGrains sampled_;
    std::vector<Vec3> reactionSum_;
    std::vector<Vec3> force_;
    std::vector<double> muOfMaterial_;
    std::vector<Vec3> noParts_;
    double stepCap_ = std::numeric_limits<double>::infinity();
    // Held between refreshes: the fluid's reaction accelerations, by particle; the particle
    // and grain ids they belong to; the time since the refresh, the steps, the last dt.
    std::vector<Vec3> heldReaction_;
    std::vector<std::int64_t> heldFluidIds_, heldGrainIds_;
    std::vector<Vec3> heldFluidX_, heldGrainX_;  // positions at the evaluation
    double heldFor_ = 0.0, lastDt_ = 0.0;
    int heldSteps_ = 0;
    bool refreshNext_ = true;
    std::int64_t refreshes_ = 0;
    bool refreshDue() const;
    PhaseTimes times_;
    bool ready_ = false;
};

// Kinetic energy of the grains, translation + rotation, J (serial: fixed order).
double kineticEnergy(const dem::Grains& grains);

}  // namespace sabo::solver
