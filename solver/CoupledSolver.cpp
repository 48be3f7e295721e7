#include "solver/CoupledSolver.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <omp.h>

#include "solver/Step.hpp"
#include "solver/core/Validate.hpp"
#include "solver/coupling/DragLaw.hpp"
#include "solver/coupling/FluidFraction.hpp"
#include "core/Error.hpp"

namespace sabo::solver {

void CouplingParams::validate(const std::string& where) const {
    // smoothing_length 0: 1.5 x the largest grain diameter.
    SABO_EXPECT(where, smoothing_length >= 0.0 && std::isfinite(smoothing_length), smoothing_length);
    SABO_EXPECT(where, forces.sphericity > 0.0 && forces.sphericity <= 1.0, forces.sphericity);
    SABO_EXPECT(where, sampling.porosity_min > 0.0 && sampling.porosity_min < 1.0, sampling.porosity_min);
    SABO_EXPECT(where, refresh_steps >= 1 && refresh_steps <= 64, refresh_steps);
    SABO_EXPECT(where, refresh_distance >= 0.0 && refresh_distance <= 1.0, refresh_distance);
}

CoupledSolver::CoupledSolver(Solver sph, dem::DemStepper dem, CouplingParams params)
    : sph_(std::move(sph)), dem_(std::move(dem)), params_(std::move(params)) {
    params_.validate();
    if (locallyAveraged()) {
        // delta-SPH diffuses rho, here the apparent density, whose jumps at a bed's edge are real.
        if (sph_.config().delta_sph > 0.0)
            throw InputError(fmt::format("coupling.model = \"locally_averaged\": simulate.delta_sph = {} is not "
                                         "supported with it (density diffusion would smooth the apparent density "
                                         "eps rho_f across a bed's edge); set it to 0 or use \"drag_buoyancy\"",
                                         sph_.config().delta_sph));
        params_.forces.stress = true;
        params_.sampling.stress_divergence = true;
        params_.sampling.porosity_from_fluid = true;
    }
    for (const auto& m : sph_.materials()) muOfMaterial_.push_back(m.mu);
}

void CoupledSolver::addWalls(const TriangleSurface& surface, const std::string& where) {
    sph_.addWalls(surface, where);
    dem_.addWalls(surface, where);
}

const std::vector<Vec3>& CoupledSolver::debrisPartForces() const {
    return dem_.partForces().size() == sph_.partNames().size() ? dem_.partForces() : noParts_;
}

namespace {
void checkSetup(const Solver& sph, const dem::DemStepper& dem) {
    if (dem.grains().size() == 0) return;
    if (sph.config().dim != 3)
        throw InputError(fmt::format("coupling: grains need a 3D run (SolverConfig dim 3; got {}): a grain is a "
                                     "sphere, and its volume cannot enter a plane-flow porosity",
                                     sph.config().dim));
    if (dem.partNames() != sph.partNames())
        throw InputError("coupling: the grains and the fluid must see the same walls (CoupledSolver::addWalls)");
}
}  // namespace

void CoupledSolver::setOutflow(std::shared_ptr<const OutflowBoundary> b) {
    outflow_ = b;
    sph_.setOutflow(std::move(b));
}

void CoupledSolver::prepare(const dem::DemState* resumeFrom) {
    checkSetup(sph_, dem_);
    dem_.initialize();
    if (resumeFrom) dem_.resume(*resumeFrom);
    const double rMax = dem_.radiusScale();
    const double hc = params_.smoothing_length > 0.0 ? params_.smoothing_length
                      : rMax > 0.0                   ? 1.5 * 2.0 * rMax
                                                     : sph_.kernel().h();
    kernel_ = std::make_unique<Kernel>(sph_.config().kernel, sph_.config().dim, hc);
    if (locallyAveraged()) {
        sph_.setWallReach(kernel_->support());  // the grains' images in the fluid fraction
        sph_.setPorous(true);
    }
    noParts_.assign(sph_.partNames().size(), Vec3::Zero());
    ready_ = true;
}

void CoupledSolver::initialize() {
    if (outflow_) requireInside(*outflow_, dem_.grains().x, dem_.grains().id, "grain", "move the grains inside the model");
    prepare(nullptr);
    sph_.initialize();
    if (locallyAveraged() && dem_.grains().size() > 0) {
        // The slurry fills the pores only: a particle seeded among grains keeps its volume and
        // intrinsic density, its mass and apparent density become eps times theirs; then the
        // fluid's rates again, with those masses (the fraction needs the wall search of the
        // first initialize).
        Particles& P = sph_.particles();
        grainGrid_.build(dem_.grains().x, kernel_->support());
        updateFluidFraction();
        for (std::size_t a = 0; a < P.size(); ++a) {
            P.m[a] *= P.eps[a];
            P.rho[a] *= P.eps[a];
        }
        sph_.initialize();
    }
    removeGrainOutflow();
    grainFluidForces();  // the coupling forces at t = 0
}

void CoupledSolver::resume(const SolverState& sphState, const dem::DemState& demState, double stepCap) {
    // A run whose grains have all left still carries their outflow and clock.
    const bool grains = dem_.grains().size() > 0 || demState.outflow.count > 0;
    prepare(grains ? &demState : nullptr);
    stepCap_ = stepCap;
    sph_.setStepCap(stepCap_);
    sph_.resume(sphState);
}

StepInfo CoupledSolver::step() {
    if (!ready_) throw std::logic_error("CoupledSolver::step before initialize() or resume()");
    const double start = omp_get_wtime(), inGrains = times_.dem + times_.coupling;
    const StepInfo info = leapfrogStep(sph_, this);
    times_.sph += (omp_get_wtime() - start) - (times_.dem + times_.coupling - inGrains);
    return info;
}

void CoupledSolver::advanceGrains(double dt) {
    if (!hadGrains()) return;
    const double t0 = omp_get_wtime();
    if (dt > 0.0) dem_.advance(dt);  // under the last evaluation's fExt
    lastDt_ = dt;
    heldFor_ += dt;
    ++heldSteps_;
    times_.dem += omp_get_wtime() - t0;
}

// Due when asked (after a checkpoint: a resumed run starts with an evaluation), after
// refresh_steps advances under the held forces, when the next advance would hold the drag
// longer than its step cap (0.2 x the grains' drag relaxation time: the bound a single step
// already keeps), or when a particle or grain has left or the fluid was reordered (the held
// reaction is by particle).
bool CoupledSolver::refreshDue() const {
    if (refreshNext_ || heldSteps_ >= params_.refresh_steps || !(heldFor_ + lastDt_ <= stepCap_)) return true;
    const Particles& P = sph_.particles();
    const dem::Grains& G = dem_.grains();
    if (P.id != heldFluidIds_ || G.id != heldGrainIds_) return true;
    // The kernel weights and the sampled velocities follow the relative positions: hold them
    // while nothing has moved more than refresh_distance h_c (5 %: W moves by a few % at most).
    const double reach = params_.refresh_distance * kernel_->h(), reach2 = reach * reach;
    double moved2 = 0.0;
    const auto n = static_cast<std::int64_t>(P.size()), m = static_cast<std::int64_t>(G.size());
#pragma omp parallel for schedule(static) reduction(max : moved2) if (n >= 4096)
    for (std::int64_t a = 0; a < n; ++a) moved2 = std::max(moved2, (P.x[a] - heldFluidX_[a]).squaredNorm());
    for (std::int64_t k = 0; k < m; ++k) moved2 = std::max(moved2, (G.x[k] - heldGrainX_[k]).squaredNorm());
    return !(moved2 <= reach2);
}

void CoupledSolver::removeGrainOutflow() {
    if (!hadGrains() || !outflow_) return;
    const double t0 = omp_get_wtime();
    dem_.removeOutside(*outflow_);
    times_.dem += omp_get_wtime() - t0;
}

void CoupledSolver::grainFluidForces() {
    dem::Grains& G = dem_.grains();
    if (!hadGrains()) return;
    const double t1 = omp_get_wtime();
    Particles& P = sph_.particles();
    if (G.size() == 0) {  // all have left: nothing to couple, no drag limit
        stepCap_ = std::numeric_limits<double>::infinity();
        sph_.setStepCap(stepCap_);
        if (locallyAveraged()) {
            P.eps.assign(P.size(), 1.0);
            sph_.refreshEquationOfState();
        }
        return;
    }
    if (!refreshDue()) {  // the held forces: the grains keep fExt, the fluid gets its held reaction
        if (params_.forces.reaction) forEachParticle(P.size(), [&](std::size_t a) { P.a[a] += heldReaction_[a]; });
        times_.coupling += omp_get_wtime() - t1;
        return;
    }
    grainGrid_.build(G.x, kernel_->support());
    updateFluidFraction();  // the grains' new positions: for the grains' porosity and the next EOS
    pairs_.build(P.x, sph_.cellGrid(), G.x, *kernel_, true);
    grainPairs_.build(G.x, grainGrid_, G.x, *kernel_, false);
    coupling::sampleFluidAtGrains(P, pairs_, G, grainPairs_, *kernel_, muOfMaterial_, params_.sampling, sampled_,
                                  &sph_.pairDensities());
    coupling::grainFluidForces(G, sampled_, params_.forces, force_);
    G.fExt = force_;
    const bool holds = params_.refresh_steps > 1;  // else nothing below is read again: no copies
    if (params_.forces.reaction) {
        if (holds) heldReaction_.assign(P.size(), Vec3::Zero());
        coupling::addReactionToFluid(P, pairs_, grainGrid_, sampled_, force_, reactionSum_, holds ? heldReaction_ : P.a,
                                     &sph_.pairDensities());
        if (holds) forEachParticle(P.size(), [&](std::size_t a) { P.a[a] += heldReaction_[a]; });
    }
    stepCap_ = dragRelaxationCap();
    sph_.setStepCap(stepCap_);
    if (holds) {
        heldFluidIds_ = P.id;
        heldGrainIds_ = G.id;
        heldFluidX_ = P.x;
        heldGrainX_ = G.x;
    }
    heldFor_ = 0.0;
    heldSteps_ = 0;
    refreshNext_ = false;
    ++refreshes_;
    times_.coupling += omp_get_wtime() - t1;
}

void CoupledSolver::updateFluidFraction() {
    if (!locallyAveraged()) return;
    Particles& P = sph_.particles();
    struct Walls {  // the fluid's wall planes and image sets
        const Solver& fluid;
        int planes(std::size_t a, mirror_wall::Plane* p) const { return fluid.wallPlanes(a, p); }
        int imageSets(std::size_t a, unsigned* m) const { return fluid.wallImageSets(a, m); }
    };
    coupling::fluidFraction<Solver::maxWallPlanes, Solver::maxWallImageSets>(
        P.x, Walls{sph_}, dem_.grains(), grainGrid_, *kernel_, params_.sampling.porosity_min, P.eps);
    // The pressure at the new fraction: what the grains sample next, and what a resume, which
    // recomputes it from rho and eps, finds (bit for bit).
    sph_.refreshEquationOfState();
}

// The drag is held constant over an advance (explicit in the slip): stable for dt < 2 tau
// with tau = m / (dF_d/d|u-v|) ~ m / (beta V / (1 - eps)); 0.2 tau keeps it accurate.
double CoupledSolver::dragRelaxationCap() const {
    if (!params_.forces.drag) return std::numeric_limits<double>::infinity();
    const dem::Grains& G = dem_.grains();
    double tauMin = std::numeric_limits<double>::infinity();
    const auto n = static_cast<std::int64_t>(G.size());
#pragma omp parallel for schedule(static) reduction(min : tauMin) if (n >= 4096)
    for (std::int64_t k = 0; k < n; ++k) {
        if (!(sampled_.shepard[k] > 0.0)) continue;
        const coupling::DragInput in{sampled_.porosity[k], 2.0 * G.radius[k], params_.forces.sphericity,
                                     sampled_.rho[k], sampled_.mu[k], params_.forces.correlation};
        const double slip = (sampled_.velocity[k] - G.v[k]).norm();
        const double K = coupling::dragCoefficientPerSolidFraction(in, slip) * dem::sphereVolume(G.radius[k]);
        if (K > 0.0) tauMin = std::min(tauMin, G.m[k] / K);
    }
    return 0.2 * tauMin;
}

double kineticEnergy(const dem::Grains& G) {
    double e = 0.0;
    for (std::size_t k = 0; k < G.size(); ++k)
        e += 0.5 * G.m[k] * G.v[k].squaredNorm() + 0.5 * G.inertia[k] * G.w[k].squaredNorm();
    return e;
}

}  // namespace sabo::solver
