// `pipeline simulate`: the run loop. Steps (README, "pipeline simulate"):
//   1. read and check the case (SimulateSetup), before any output exists;
//   2. build the solver: walls, then fluid blocks (or the checkpoint with --resume);
//   3. step to end_time, writing snapshots, probe rows and checkpoints on their
//      simulated-time schedules, with a progress line;
//   4. write the last snapshot and summary.json and rename simulate.partial -> simulate.
// Schedules are indices (output k at k * interval), so a resumed run writes exactly the
// rows and snapshots an uninterrupted one would.
#include "pipeline/simulate/Simulate.hpp"

#include "pipeline/simulate/FlowProbes.hpp"
#include "pipeline/simulate/HazardMaxima.hpp"
#include "pipeline/simulate/SectionFlux.hpp"
#include "pipeline/simulate/RestDetector.hpp"

#include <csignal>
#include <cstdio>
#include <fstream>
#include <limits>
#include <memory>
#include <optional>
#include <unistd.h>

#include <fmt/format.h>
#include <nlohmann/json.hpp>
#include <omp.h>
#include <spdlog/spdlog.h>

#include "pipeline/case/CaseInfo.hpp"
#include "pipeline/case/OutputDir.hpp"
#include "pipeline/measures/RunFiles.hpp"
#include "pipeline/simulate/SimulateParameters.hpp"
#include "pipeline/simulate/SimulateProgress.hpp"
#include "pipeline/simulate/SimulateSetup.hpp"
#include "pipeline/simulate/TerrainSimulate.hpp"
#include "solver/io/Checkpoint.hpp"
#include "solver/io/GrainSnapshot.hpp"
#include "solver/io/Hdf5.hpp"
#include "solver/io/Probes.hpp"
#include "solver/io/Snapshot.hpp"
#include "solver/io/Walls.hpp"
#include "core/Error.hpp"

namespace sabo {

namespace fs = std::filesystem;
namespace io = solver::io;
using solver::Vec3;
namespace dem = solver::dem;

namespace {

// The globals: a signal handler may only set flags (and write(2)). The first signal stops the
// run at the end of its step, which then writes a checkpoint; a second one says so and that a
// third quits without it (impatient users pressed twice and lost a run that had no checkpoint
// yet); the third ends the process at once (the previous checkpoint, if any, stays intact:
// checkpoints are written under a temporary name and renamed).
volatile std::sig_atomic_t gStopSignal = 0, gSignals = 0, gHaveCheckpoint = 0;
extern "C" void onStopSignal(int sig) {
    gSignals = gSignals + 1;
    if (gSignals >= 3) std::_Exit(128 + sig);
    if (gSignals == 2) {
        static const char withOne[] =
            "\nsimulate: writing the checkpoint to continue from; press Ctrl-C once more to quit without it "
            "(the previous checkpoint stays)\n";
        static const char none[] =
            "\nsimulate: writing the checkpoint to continue from; press Ctrl-C once more to quit without it "
            "(there is no checkpoint yet: nothing could be resumed)\n";
        if (gHaveCheckpoint) (void)!::write(STDERR_FILENO, withOne, sizeof withOne - 1);
        else (void)!::write(STDERR_FILENO, none, sizeof none - 1);
        return;
    }
    gStopSignal = sig;
}

class StopSignals {
public:
    StopSignals() {
        gStopSignal = 0;
        gSignals = 0;
        gHaveCheckpoint = 0;
        oldInt_ = std::signal(SIGINT, onStopSignal);
        oldTerm_ = std::signal(SIGTERM, onStopSignal);
    }
    ~StopSignals() {
        std::signal(SIGINT, oldInt_);
        std::signal(SIGTERM, oldTerm_);
    }
    StopSignals(const StopSignals&) = delete;
    StopSignals& operator=(const StopSignals&) = delete;

private:
    void (*oldInt_)(int);
    void (*oldTerm_)(int);
};

// Event k of a schedule is due at k * interval.
struct Schedule {
    double interval;
    double next = 0;  // index of the next event (a double: stored in checkpoints as is)
    bool due(double t) const { return t >= next * interval; }
    void advance(double t) {
        while (next * interval <= t) next += 1;
    }
};

double kineticEnergy(const solver::Particles& p) {
    double e = 0;  // serial: a fixed summation order
    for (std::size_t i = 0; i < p.size(); ++i) e += 0.5 * p.m[i] * p.v[i].squaredNorm();
    return e;
}
Vec3 momentum(const solver::Particles& p) {
    Vec3 s = Vec3::Zero();
    for (std::size_t i = 0; i < p.size(); ++i) s += p.m[i] * p.v[i];
    return s;
}
double totalMass(const solver::Particles& p) {
    double s = 0;
    for (double m : p.m) s += m;
    return s;
}

// The keys the run's messages name.
struct KeyNames {
    std::string velocityScale, cfl, stopAtRest;
    std::vector<std::string> runControl;
};
KeyNames keyNames() {
    const auto& run = runParameters();
    KeyNames k;
    k.velocityScale = run.key(&SimulationCase::velocityScale).name();
    k.cfl = numericsParameters().key(&solver::SolverConfig::cfl).name();
    k.stopAtRest = run.key(in(&SimulationCase::rest, &SimulationCase::RestRule::enabled)).name();
    k.runControl = run.runControlKeys();
    return k;
}

// What differs between the run a checkpoint was written for and this one, for the message.
std::string changesSince(const io::Checkpoint& c, const SimulationCase& sc, const std::vector<std::string>& parts,
                         const std::vector<std::string>& materials) {
    std::vector<std::string> changes = fingerprintChanges(c.fingerprint, sc.fingerprint);
    if (c.partNames != parts)
        changes.push_back(fmt::format("wall parts: {} in the checkpoint, {} now", fmt::join(c.partNames, ", "),
                                      fmt::join(parts, ", ")));
    if (c.materialNames != materials)
        changes.push_back(fmt::format("materials: {} in the checkpoint, {} now", fmt::join(c.materialNames, ", "),
                                      fmt::join(materials, ", ")));
    const std::size_t shown = std::min<std::size_t>(changes.size(), 12);
    std::string out = fmt::format("{}", fmt::join(changes.begin(), changes.begin() + shown, "; "));
    if (shown < changes.size()) out += fmt::format("; and {} more", changes.size() - shown);
    return out;
}

// Rows of a probes file (its lines but the header, blank ones aside).
std::size_t countProbeRows(const fs::path& file) {
    std::ifstream in(file);
    std::string line;
    std::size_t rows = 0;
    for (bool header = true; std::getline(in, line); header = false)
        if (!header && !line.empty()) ++rows;
    return rows;
}

}  // namespace

int simulate(const CaseFile& cf, const SimulateOptions& o) {
    const KeyNames keys = keyNames();
    // 1. The case, checked before anything is written.
    // gmsh::initialize (reading .msh walls) resets OpenMP to 1 thread: restore the default.
    const int defaultThreads = omp_get_max_threads();
    const SimulationCase sc = readSimulationCase(cf, {o.outDir, o.scenario});
    const std::string stage = simulateStageName(o.scenario);
    const int threads = o.threads > 0 ? o.threads : sc.threads;
    omp_set_num_threads(threads > 0 ? threads : defaultThreads);
    const fs::path checkpointName = "checkpoint.h5";
    const fs::path resumeFrom = o.outDir / (stage + ".partial") / checkpointName;
    if (o.resume && !fs::exists(resumeFrom))
        throw InputError(fmt::format("--resume: nothing to resume: {} does not exist (run without --resume to start)",
                                     resumeFrom.string()));

    // 2. Solver with walls and particles (fresh: overlap checked here, still before output).
    const std::unique_ptr<solver::CoupledSolver> run = buildCoupledSolver(sc, !o.resume);
    solver::Solver& solver = run->sph();
    const dem::Grains& grains = run->dem().grains();
    const bool hasGrains = !sc.grains.empty();
    std::vector<std::string> materialNames;
    for (const auto& m : sc.materials) materialNames.push_back(m.name);
    const std::size_t parts = solver.partNames().size();

    if (!o.resume && fs::exists(resumeFrom))
        spdlog::warn("simulate: starting afresh; the interrupted run in {} is discarded (--resume continues it)",
                     resumeFrom.parent_path().string());
    if (fs::exists(o.outDir / stage))
        spdlog::info("simulate: {} holds an earlier run; it stays until this one completes and replaces it",
                     (o.outDir / stage).string());
    StagedOutput staged(o.outDir, {stage}, o.resume ? StagedOutput::Start::Continue : StagedOutput::Start::Fresh);
    const fs::path dir = staged.partial(stage);
    // The files are in the case's CRS (the solver's positions + the local origin, in double),
    // so that they overlay the rasters and meshes of build-terrain.
    const Vec3 origin = sc.terrain ? Vec3{sc.terrain->originX, sc.terrain->originY, 0.0} : Vec3::Zero();
    io::SnapshotSeries series(dir, sc.config.dim, materialNames, origin);
    std::optional<io::GrainSnapshotSeries> grainSeries;  // same index and times as `series`
    if (hasGrains) grainSeries.emplace(dir, sc.grains.materialNames(), origin);
    auto writeSnapshot = [&](double t, std::int64_t step) {
        series.write(solver.particles(), t, step, solver.particleVolumes(), run->slurryOutflow());
        if (grainSeries) grainSeries->write(grains, t, step, run->debrisOutflow());
    };
    std::vector<solver::TriangleSurface> walls;
    for (const auto& r : sc.rigids) walls.push_back(r.surface);
    io::writeWalls(dir, walls, origin);
    if (sc.terrain) {
        std::size_t grains = 0;
        for (const auto& g : sc.terrain->sediments) grains += g.centres.size();
        if (!o.resume) writeGrains(dir, *sc.terrain);
        spdlog::info("simulate: solving in local coordinates x = x_crs - ({:.3f}, {:.3f}); the snapshots and walls "
                     "are written in {}; walls: {}",
                     sc.terrain->originX, sc.terrain->originY, sc.terrain->crsName, fmt::join(solver.partNames(), ", "));
        if (grains && !hasGrains)
            spdlog::warn("simulate: {} DEM grains seeded in the sediment zones are written to grains.h5/grains_seeded.xdmf "
                         "for inspection but NOT simulated: the case has no [[grain_material]] for them",
                         grains);
    }
    Schedule outputs{sc.outputInterval}, probeRows{sc.probeInterval}, checkpoints{sc.checkpointInterval};
    std::vector<Vec3> impulse(parts, Vec3::Zero());  // of the fluid on each part since the last probe row, N s
    std::vector<Vec3> impulseDebris(parts, Vec3::Zero());  // of the grains
    double probeSince = 0.0;
    std::unique_ptr<io::ProbeFile> probes;
    // Terrain runs: front chainage, fastest particle, slurry depth at the monitors.
    std::optional<FlowProbes> flow;
    // Weak compressibility (docs/physics.md 2): c0 >= 10 v_max was checked against the
    // velocity scale before the run; the run checks it against the speeds it reaches.
    double c0Min = std::numeric_limits<double>::infinity(), maxSpeed = 0.0, maxSpeedAt = 0.0;
    for (const auto& m : sc.materials) c0Min = std::min(c0Min, m.c0);
    bool machWarned = false;
    std::optional<HazardMaxima> hazard;  // per-cell maxima of flow depth, speed, rho v^2; arrival time
    std::optional<SectionFlux> sections;  // discharge through the zones' cross-sections
    // After every step: the hazard maps, the sections' discharge and the fastest particle
    // (summary.json's max_speed), so that nothing between two probe rows is missed. A probe
    // row, written after the step's sample, reads the same fastest speed and volumes.
    std::vector<double> stepVolumes;  // the particles' volumes (terrain runs), storage reused
    double fastest = 0.0;             // m/s, now
    auto sampleStep = [&]() {
        fastest = 0.0;
        for (const Vec3& v : solver.particles().v) fastest = std::max(fastest, v.squaredNorm());
        fastest = std::sqrt(fastest);
        if (fastest > maxSpeed) maxSpeed = fastest, maxSpeedAt = solver.time();
        if (!hazard && !sections) return;
        solver.particleVolumes(stepVolumes);
        if (hazard) hazard->sample(solver.particles(), stepVolumes, solver.time());
        if (sections) sections->step(solver.particles(), stepVolumes, grains);
    };
    if (sc.terrain) {
        flow.emplace(*sc.terrain, sc.terrain->monitorRadius, hasGrains);
        hazard.emplace(sc.terrain->dem, Vec2{sc.terrain->originX, sc.terrain->originY}, sc.arrivalDepth);
        if (!sc.terrain->sections.empty()) {
            std::vector<Vec2> thalweg;
            for (const auto& p : sc.terrain->thalweg) thalweg.push_back({p[0], p[1]});
            sections.emplace(sc.terrain->sections, thalweg);
        }
    }
    std::vector<std::string> flowColumns = flow ? flow->columns() : std::vector<std::string>{};
    std::optional<RestDetector> rest;  // the case's stop_at_rest
    bool atRest = false;
    if (sc.rest.enabled) {
        rest.emplace(sc.rest);
        flowColumns.push_back("moving_mass_fraction");
    }
    // The outflow boundary: what has left the model so far (cumulative), per phase.
    const bool outflow = sc.outflow.active();
    if (outflow)
        for (const char* c : {"outflow_slurry_kg", "outflow_slurry_m3", "outflow_particles", "outflow_debris_kg",
                              "outflow_debris_solid_m3", "outflow_grains"})
            flowColumns.push_back(c);
    if (sections)
        for (const auto& c : sections->columns()) flowColumns.push_back(c);
    // Energy available to the flow: potential over the case height plus kinetic at the
    // velocity scale (which covers the initial speeds). Walls do no net work, so more
    // than twice that is an instability, not physics.
    double energyBound = std::numeric_limits<double>::infinity();  // set once the particles exist

    auto writeCheckpoint = [&] {
        std::vector<double> J, JD;
        for (const Vec3& j : impulse) J.insert(J.end(), {j.x(), j.y(), j.z()});
        for (const Vec3& j : impulseDebris) JD.insert(JD.end(), {j.x(), j.y(), j.z()});
        io::Checkpoint c{solver.state(), solver.partNames(), materialNames, sc.fingerprint,
                         {{"schedule", {outputs.next, probeRows.next, checkpoints.next, double(series.snapshots().size())}},
                          {"probe_impulse", J},
                          {"probe_impulse_debris", JD},
                          {"probe_since", {probeSince}}},
                         std::nullopt};
        c.run["max_speed"] = {maxSpeed, maxSpeedAt};
        if (hazard) c.run["hazard_maxima"] = hazard->state();
        if (sections) c.run["sections"] = sections->totals();
        if (rest) c.run["rest"] = rest->state();
        if (hasGrains) c.grains = io::GrainCheckpoint{grains, run->dem().state(), run->stepCap()};
        io::writeCheckpoint(dir / checkpointName, solver.particles(), c);
        gHaveCheckpoint = 1;
        if (hasGrains) run->refreshCouplingNextStep();  // as a run resumed from here does
    };
    auto writeProbe = [&](const solver::StepInfo& s, bool instantaneous) {
        io::ProbeRow row{s.time, s.dt, s.step, std::string(solver::toString(s.criterion)),
                         kineticEnergy(solver.particles()), momentum(solver.particles()), {}, solver::kineticEnergy(grains),
                         {}, {}};
        for (std::size_t k = 0; k < grains.size(); ++k) row.momentum += grains.m[k] * grains.v[k];
        const solver::OutflowTally &outSlurry = run->slurryOutflow(), &outDebris = run->debrisOutflow();
        if (flow)  // a terrain run: sampleStep filled stepVolumes (its hazard maps need them)
            row.extras = flow->sample(solver.particles(), stepVolumes, grains,
                                      grains.size() + std::size_t(outDebris.count), fastest);
        if (rest) {
            const double moving = rest->movingFraction(solver.particles(), grains);
            row.extras.push_back(moving);
            atRest = rest->update(s.time, moving);
        }
        if (outflow)
            for (double x : {outSlurry.mass, outSlurry.volume, double(outSlurry.count), outDebris.mass, outDebris.volume,
                             double(outDebris.count)})
                row.extras.push_back(x);
        if (sections)
            for (double x : sections->totals()) row.extras.push_back(x);
        if (!machWarned && maxSpeed > 0.1 * c0Min) {
            machWarned = true;
            spdlog::warn("simulate: at t = {:.4g} s a particle moves at {:.3g} m/s, Mach {:.3f} > 0.1 for c0 = {:.4g} m/s: "
                         "density errors may exceed ~1% there; a larger {} (or c0) keeps the run weakly compressible "
                         "(summary.json: max_mach)",
                         maxSpeedAt, maxSpeed, maxSpeed / c0Min, c0Min, keys.velocityScale);
        }
        const double span = s.time - probeSince;
        for (std::size_t k = 0; k < parts; ++k)
        {
            const bool now = instantaneous || !(span > 0);
            row.partForces.push_back(now ? solver.partForces()[k] : Vec3(impulse[k] / span));
            row.debrisForces.push_back(now ? run->debrisPartForces()[k] : Vec3(impulseDebris[k] / span));
        }
        const double energy = row.kineticEnergy + row.kineticEnergyDebris;
        if (!std::isfinite(energy) || energy > energyBound)
            throw std::runtime_error(fmt::format("the run diverged at t = {} s (step {}, dt = {:.3g} s limited by {}): "
                                                 "kinetic energy {:.4g} J exceeds twice the energy available to the "
                                                 "flow ({:.4g} J); try a smaller {} or a larger material c0",
                                                 s.time, s.step, s.dt, row.criterion, energy, energyBound, keys.cfl));
        probes->write(row);
        std::fill(impulse.begin(), impulse.end(), Vec3::Zero());
        std::fill(impulseDebris.begin(), impulseDebris.end(), Vec3::Zero());
        probeSince = s.time;
    };

    if (o.resume) {
        const io::Checkpoint c = [&] {
            try {
                return io::readCheckpoint(resumeFrom, solver.particles());
            } catch (const solver::io::hdf5::Error& e) {  // a damaged file is bad input: say what to do
                throw InputError(fmt::format("--resume: the checkpoint {} cannot be read ({}); remove {} to start the "
                                             "run afresh",
                                             resumeFrom.string(), e.what(), resumeFrom.parent_path().string()));
            }
        }();
        if (c.fingerprint != sc.fingerprint || c.partNames != solver.partNames() || c.materialNames != materialNames)
            throw InputError(fmt::format("{}: --resume: the checkpoint {} was written for different physics, walls or "
                                         "materials ({}); only {} may change between runs",
                                         cf.file().string(), resumeFrom.string(),
                                         changesSince(c, sc, solver.partNames(), materialNames),
                                         fmt::join(keys.runControl, ", ")));
        const auto& sched = c.run.at("schedule");
        outputs.next = sched.at(0), probeRows.next = sched.at(1), checkpoints.next = sched.at(2);
        const auto& J = c.run.at("probe_impulse");
        for (std::size_t k = 0; k < parts; ++k) impulse[k] = {J.at(3 * k), J.at(3 * k + 1), J.at(3 * k + 2)};
        if (hasGrains) {
            const auto& JD = c.run.at("probe_impulse_debris");
            for (std::size_t k = 0; k < parts; ++k) impulseDebris[k] = {JD.at(3 * k), JD.at(3 * k + 1), JD.at(3 * k + 2)};
        }
        probeSince = c.run.at("probe_since").at(0);
        if (hazard) hazard->restore(c.run.at("hazard_maxima"));
        if (sections) {
            if (!c.run.count("sections"))
                throw InputError(fmt::format("{}: --resume: the checkpoint {} was written without the zones' sections; "
                                             "run again without --resume",
                                             cf.file().string(), resumeFrom.string()));
            sections->restore(c.run.at("sections"));
        }
        if (rest) {
            if (!c.run.count("rest"))
                throw InputError(fmt::format("{}: --resume: the checkpoint {} was written without {}; resume with the "
                                             "setting it was started with",
                                             cf.file().string(), resumeFrom.string(), keys.stopAtRest));
            rest->restore(c.run.at("rest"));
        }
        maxSpeed = c.run.at("max_speed").at(0), maxSpeedAt = c.run.at("max_speed").at(1);
        machWarned = maxSpeed > 0.1 * c0Min;
        if (hasGrains != c.grains.has_value())
            throw InputError(fmt::format("{}: --resume: the checkpoint {} {} grains but the case {}", cf.file().string(),
                                         resumeFrom.string(), c.grains ? "has" : "has no", hasGrains ? "has" : "has none"));
        if (c.grains) {
            run->dem().grains() = c.grains->grains;
            run->resume(c.state, c.grains->dem, c.grains->stepCap);
        } else {
            run->resume(c.state, {}, std::numeric_limits<double>::infinity());
        }
        if (sections) sections->start(solver.particles(), grains);
        series.resumeAfter(static_cast<std::size_t>(sched.at(3)));
        if (grainSeries) grainSeries->resumeAfter(static_cast<std::size_t>(sched.at(3)));
        probes = std::make_unique<io::ProbeFile>(dir / kProbesFile, solver.partNames(), c.state.step, flowColumns);
        spdlog::info("simulate: resuming {} at t = {} s, step {} ({} snapshots so far)", resumeFrom.string(),
                     solver.time(), solver.stepCount(), series.snapshots().size());
    } else {
        run->initialize();
        if (sections) sections->start(solver.particles(), grains);
        probes = std::make_unique<io::ProbeFile>(dir / kProbesFile, solver.partNames(), -1, flowColumns);
        const solver::StepInfo start{0, 0.0, 0.0, solver::StepCriterion::Cfl};
        sampleStep();
        writeProbe(start, true);
        probeRows.advance(0.0);
        writeSnapshot(0.0, 0);
        outputs.advance(0.0);
        checkpoints.advance(0.0);
    }
    // Released: what is in the run plus what has left it (a resumed run's arrays hold only the former).
    double grainMass = run->debrisOutflow().mass;
    for (double m : grains.m) grainMass += m;
    const double mass0 = totalMass(solver.particles()) + run->slurryOutflow().mass;
    energyBound = 2.0 * (mass0 + grainMass) * (sc.config.gravity.norm() * sc.fallHeight + 0.5 * sc.velocityScale * sc.velocityScale);
    spdlog::info("simulate: {} particles ({}D, L0 = {:.4g} m, h = {:.4g} m), {} materials (c0 = {:.4g} m/s for velocity "
                 "scale {:.4g} m/s), {} wall parts, {} threads; to t = {} s, snapshots every {} s",
                 solver.particles().size(), sc.config.dim, sc.config.particle_spacing, solver.kernel().h(),
                 sc.materials.size(), sc.materials[0].c0, sc.velocityScale, parts, omp_get_max_threads(), sc.endTime,
                 sc.outputInterval);

    if (outflow)
        spdlog::info("simulate: outflow boundary: particles and grains leave the run when {} (so far: {} particles, {} "
                     "grains)",
                     fmt::join(outflowRuleText(sc.outflow), " or "), run->slurryOutflow().count,
                     run->debrisOutflow().count);

    // 3. The run.
    const StopSignals signals;
    SimulateProgress progress(solver.time(), sc.endTime, solver.stepCount(), isatty(fileno(stderr)) != 0);
    bool stopped = false;
    solver::StepInfo last{solver.stepCount(), solver.time(), 0.0, solver::StepCriterion::Cfl};
    // Gates (rigid[].lifted_at): from that time on the grains no longer touch the part.
    std::vector<std::pair<double, int>> gates;  // (time, DEM part)
    if (hasGrains)
        for (const auto& r : sc.rigids)
            if (std::isfinite(r.liftedAt))
                for (const auto& name : r.surface.partNames) {
                    const auto& names = run->dem().partNames();
                    gates.emplace_back(r.liftedAt, int(std::find(names.begin(), names.end(), name) - names.begin()));
                }
    auto liftDue = [&](double t) {
        for (const auto& [at, part] : gates)
            if (at <= t && !run->dem().lifted(part)) {
                run->dem().liftPart(part);
                spdlog::info("simulate: t = {:.4g} s: wall part '{}' lifted (the grains no longer touch it)", t,
                             run->dem().partNames()[part]);
            }
    };
    try {
        while (solver.time() < sc.endTime) {
            liftDue(solver.time());
            last = run->step();
            sampleStep();
            for (std::size_t k = 0; k < parts; ++k) {
                impulse[k] += last.dt * solver.partForces()[k];
                impulseDebris[k] += last.dt * run->debrisPartForces()[k];
            }
            if (probeRows.due(last.time)) {
                writeProbe(last, false);
                probeRows.advance(last.time);
                if (atRest) {
                    spdlog::info("simulate: the flow has come to rest: under {:.3g}% of the mass faster than {} m/s "
                                 "since t = {:.4g} s; the run ends at t = {:.4g} s ({})",
                                 100 * sc.rest.massFraction, sc.rest.speed, *rest->restSince(), last.time,
                                 keys.stopAtRest);
                    break;
                }
            }
            if (outputs.due(last.time)) {
                writeSnapshot(last.time, last.step);
                outputs.advance(last.time);
            }
            if (checkpoints.due(last.time)) {
                writeCheckpoint();
                checkpoints.advance(last.time);
            }
            progress.update(last.time, last.step);
            if (gStopSignal || (o.stopAt && last.time >= *o.stopAt && last.time < sc.endTime)) {
                stopped = true;
                break;
            }
        }
        if (stopped) {
            writeCheckpoint();
            progress.finish(solver.time(), solver.stepCount());
            staged.keep();
            spdlog::warn("simulate: {} at t = {} s (step {}); checkpoint written to {}. Continue with:\n  {}",
                         gStopSignal ? "interrupted" : "stopped (--stop-at)", solver.time(), solver.stepCount(),
                         (dir / checkpointName).string(), o.commandLine);
            return kInterrupted;
        }
        // 4. Last snapshot and probe row at the end time, summary, rename.
        if (series.snapshots().back().step != solver.stepCount())
            writeSnapshot(solver.time(), solver.stepCount());
        if (probeSince != solver.time()) writeProbe(last, false);
        writeCheckpoint();
        if (hazard) hazard->write(dir);
    } catch (...) {
        progress.finish(solver.time(), solver.stepCount());
        if (solver.stepCount() > 0 && fs::exists(dir / checkpointName)) {
            staged.keep();
            spdlog::error("simulate: failed at t = {} s; the partial output and its last checkpoint are kept in {}",
                          solver.time(), dir.string());
        }
        if (fs::exists(o.outDir / stage))
            spdlog::warn("simulate: {} is from an earlier run that completed, not from this one (it is replaced "
                         "only when a run completes); analyse would read that earlier run",
                         (o.outDir / stage).string());
        throw;
    }
    progress.finish(solver.time(), solver.stepCount());

    const double massEnd = totalMass(solver.particles());
    const solver::OutflowTally &outSlurry = run->slurryOutflow(), &outDebris = run->debrisOutflow();
    double grainMassEnd = 0.0;
    for (double m : grains.m) grainMassEnd += m;
    nlohmann::json summary = {
        {"case", {{"file", cf.file().string()}, {"name", readCaseInfo(cf).name}}},
        {"particles", solver.particles().size()},
        {"dimension", sc.config.dim},
        {"particle_spacing_m", sc.config.particle_spacing},
        {"smoothing_length_m", solver.kernel().h()},
        {"velocity_scale_m_s", sc.velocityScale},
        {"max_speed_m_s", maxSpeed},
        {"max_speed_time_s", maxSpeedAt},
        {"max_mach", maxSpeed / c0Min},
        {"end_time_s", solver.time()},
        {"probe_rows", countProbeRows(dir / kProbesFile)},  // analyse refuses a probes.csv cut short
        {"stopped_at_rest", atRest},
        {"steps", solver.stepCount()},
        {"mean_step_s", solver.stepCount() > 0 ? solver.time() / double(solver.stepCount()) : 0.0},
        {"snapshots", series.snapshots().size()},
        {"threads", omp_get_max_threads()},
        {"wall_seconds_this_process", progress.elapsedSeconds()},
        {"steps_per_second", progress.stepsPerSecond(solver.stepCount())},
        {"particle_steps_per_second", progress.stepsPerSecond(solver.stepCount()) * double(solver.particles().size())},
        {"pair_interactions_last_step", solver.lastPairCount()},
        {"mass_kg", massEnd},
        // In the run plus what left it, against what was released (0 to rounding).
        {"mass_change_relative", mass0 > 0 ? (massEnd + outSlurry.mass - mass0) / mass0 : 0.0},
        {"parts", solver.partNames()},
        {"dem_grains", grains.size()},
        {"outflow",
         {{"rule", !outflow ? std::string("none")
                            : fmt::format("removed when {}", fmt::join(outflowRuleText(sc.outflow), " or "))},
          {"slurry", {{"released_kg", mass0}, {"in_model_kg", massEnd}, {"outflow_kg", outSlurry.mass},
                      {"outflow_m3", outSlurry.volume}, {"outflow_particles", outSlurry.count},
                      {"particles_in_model", solver.particles().size()}}},
          {"debris", {{"released_kg", grainMass}, {"in_model_kg", grainMassEnd}, {"outflow_kg", outDebris.mass},
                      {"outflow_solid_m3", outDebris.volume}, {"outflow_grains", outDebris.count},
                      {"grains_in_model", grains.size()}}}}},
        {"dem_substeps", run->dem().substepCount()},
        {"coupling_refreshes", run->couplingRefreshes()},
        // analyse counts the deposit's slurry and grains once when the fluid knew its fraction
        {"coupling_model", run->params().model == solver::CouplingModel::LocallyAveraged ? "locally_averaged"
                                                                                         : "drag_buoyancy"},
        {"phase_seconds", {{"sph", run->phaseTimes().sph}, {"dem", run->phaseTimes().dem},
                           {"coupling", run->phaseTimes().coupling}}},
    };
    if (sc.terrain) {
        std::size_t grains = 0;
        for (const auto& g : sc.terrain->sediments) grains += g.centres.size();
        summary["scenario"] = o.scenario;
        summary["removed_structures"] = sc.terrain->removedStructures;
        summary["local_origin"] = {{"x_m", sc.terrain->originX},
                                   {"y_m", sc.terrain->originY},
                                   {"crs", sc.terrain->crsName},
                                   {"meaning", "positions are local: x_crs = x + x_m, y_crs = y + y_m, z unchanged"}};
        summary["hazard_maps"] = hazardMapFiles();
        summary["grains"] = {{"seeded", grains},
                             {"simulated", hasGrains},
                             {"note", hasGrains ? "seeded in the sediment zones (grains.h5) and simulated (grains.xdmf)"
                                                : "seeded and written to grains.h5 for inspection only: the case has no "
                                                  "[[grain_material]]"}};
    }
    std::ofstream(dir / "summary.json") << summary.dump(2) << '\n';
    staged.commit();
    spdlog::info("simulate: done, t = {} s in {} steps ({:.0f} steps/s); {} snapshots in {}", solver.time(),
                 solver.stepCount(), progress.stepsPerSecond(solver.stepCount()), series.snapshots().size(),
                 (o.outDir / stage).string());
    return 0;
}

}  // namespace sabo
