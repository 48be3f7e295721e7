#include "pipeline/simulate/SimulateSetup.hpp"

#include "pipeline/simulate/CountGuard.hpp"

#include "pipeline/simulate/BasalParameters.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include "pipeline/rigid/Surfaces.hpp"
#include "pipeline/simulate/SimulateParameters.hpp"
#include "pipeline/simulate/TerrainSimulate.hpp"
#include "solver/core/HydrostaticStart.hpp"
#include "solver/core/ParticleFill.hpp"
#include "solver/walls/RigidSurface.hpp"
#include "core/Error.hpp"

namespace sabo {

using solver::Vec3;

namespace {

// A position as the case file writes a vector, for the overlap messages.
std::string text(const Vec3& v) { return fmt::format("[{}, {}, {}]", v.x(), v.y(), v.z()); }

// Materials without c0 (it depends on the velocity scale, known once fluids and walls are).
// A grains-only case (no [[fluid]]) may declare none: the fluid solver still wants one, which
// no particle uses.
std::vector<solver::MaterialParams> readMaterials(const CaseFile& cf, bool grainsOnly) {
    std::vector<solver::MaterialParams> out = materialParameters().readAll(cf);
    if (out.empty() && grainsOnly) out.emplace_back();
    if (out.empty())
        throw InputError(cf.file().string() + ": no [[material]] table: simulate needs at least one material");
    return out;
}

// No [[fluid]] is allowed when the case has [[grains]] (a dry granular run, docs/validation.md V10).
std::vector<FluidBlock> readFluids(const CaseFile& cf, const std::vector<solver::MaterialParams>& materials,
                                   const solver::SolverConfig& c, bool hasGrains) {
    if (fluidParameters().count(cf) == 0 && !hasGrains)
        throw InputError(cf.file().string() + ": no [[fluid]] table: simulate needs at least one fluid block "
                                              "(or [[grains]] for a dry granular run)");
    return fluidParameters().readAll(cf, FluidContext{materials, c});
}

// The fluid blocks' particles and the grain blocks' grains, estimated before any is made
// (CountGuard.hpp; a terrain case's source and sediment zones are guarded where they are read).
void guardSeedCounts(const CaseFile& cf, const SimulationCase& sc) {
    const double L0 = sc.config.particle_spacing;
    double particles = 0;
    for (const auto& b : sc.fluids) {
        const Vec3 e = (b.hi - b.lo).cwiseMax(Vec3::Zero());
        particles += sc.config.dim == 2 ? (e.x() / L0) * (e.z() / L0) : (e.x() / L0) * (e.y() / L0) * (e.z() / L0);
        guardCount(particles, sc.maxParticles, fmt::format("{}: {} (with the blocks before it)", cf.file().string(), b.key),
                   "SPH particles", "simulate.max_particles",
                   fmt::format("use a larger simulate.particle_spacing (now {} m) or a smaller block", L0));
    }
    double grains = 0;
    for (const auto& g : sc.grains.blocks) {
        const Vec3 e = (g.block.hi - g.block.lo).cwiseMax(Vec3::Zero());
        grains += e.x() * e.y() * e.z() * (1.0 - g.block.porosity) / g.block.sizes.meanVolume();
        guardCount(grains, sc.maxGrains, fmt::format("{}: {} (with the blocks before it)", cf.file().string(), g.key),
                   "DEM grains", "simulate.max_grains", "use larger grains or a smaller block");
    }
}

}  // namespace

std::vector<std::string> outflowRuleText(const SimulationCase::OutflowRule& r) {
    std::vector<std::string> out;
    if (!r.part.empty()) out.push_back(fmt::format("the plan position (x, y) leaves the footprint of wall part '{}'", r.part));
    if (r.box)
        out.push_back(fmt::format("the position leaves the box [{}]", fmt::join(*r.box, ", ")));
    if (std::isfinite(r.depth)) out.push_back(fmt::format("z falls {} m below the lowest wall node", r.depth));
    return out;
}

std::shared_ptr<const solver::OutflowBoundary> outflowBoundary(const SimulationCase& sc) {
    const auto& r = sc.outflow;
    if (!r.active()) return nullptr;
    auto b = std::make_shared<solver::OutflowBoundary>();
    double low = std::numeric_limits<double>::infinity();
    for (const auto& rigid : sc.rigids) {
        for (const Vec3& x : rigid.surface.nodes) low = std::min(low, x.z());
        for (std::size_t p = 0; p < rigid.surface.partNames.size(); ++p)
            if (rigid.surface.partNames[p] == r.part) b->footprint.emplace(rigid.surface, int(p));
    }
    if (r.box) b->box = solver::OutflowBoundary::Box{{(*r.box)[0], (*r.box)[1], (*r.box)[2]},
                                                     {(*r.box)[3], (*r.box)[4], (*r.box)[5]}, sc.config.dim == 3};
    if (std::isfinite(r.depth)) b->floorZ = low - r.depth;
    return b;
}

namespace {
// FNV-1a (64 bit) over a wall's node coordinates, triangles and part indices: a wall moved,
// reshaped or re-meshed between a checkpoint and its resume changes it.
std::uint64_t geometryDigest(const solver::TriangleSurface& s) {
    std::uint64_t h = 14695981039346656037ull;
    auto bytes = [&](const void* p, std::size_t n) {
        for (std::size_t k = 0; k < n; ++k) h = (h ^ static_cast<const unsigned char*>(p)[k]) * 1099511628211ull;
    };
    bytes(s.nodes.data(), s.nodes.size() * sizeof(solver::Vec3));
    bytes(s.triangles.data(), s.triangles.size() * sizeof(s.triangles[0]));
    bytes(s.part.data(), s.part.size() * sizeof(int));
    return h;
}
}  // namespace

SimulationCase readSimulationCase(const CaseFile& cf, const SimulationInputs& in) {
    const auto& run = runParameters();
    const Key spacing = geometryParameters().key(&solver::SolverConfig::particle_spacing);
    const Key endTime = run.key(&SimulationCase::endTime);
    cf.requireTable(run.table(), fmt::format("`pipeline simulate` needs [{}] with {} and {}", run.table(),
                                             spacing.name(), endTime.name()));
    const bool terrain = isTerrainCase(cf);
    SimulationCase sc;
    sc.file = cf.file().string();
    geometryParameters().read(cf, sc.config);
    numericsParameters().read(cf, sc.config);
    run.read(cf, sc, RunContext{terrain});
    const bool grainsOnly = !terrain && fluidParameters().count(cf) == 0 && grainParameters().count(cf) > 0;
    sc.materials = readMaterials(cf, grainsOnly);
    const Key dtMax = numericsParameters().key(&solver::SolverConfig::dt_max);
    if (grainsOnly && !cf.has(dtMax.name()))  // no particle sets a CFL step: the grains sub-cycle within this one
        throw InputError(fmt::format("{}: {} is required in a case without [[fluid]]: with no fluid particle nothing "
                                     "else bounds the step the grains sub-cycle within (e.g. the probe interval)",
                                     cf.file().string(), dtMax.name()));
    const SeedingOptions seeding = terrain ? seedingParameters().from(cf) : SeedingOptions{};
    if (terrain) {
        readTerrainCase(cf, in, seeding, sc);
    } else {
        if (!in.scenario.empty() && !scenario(cf, in.scenario).removeStructures.empty())
            bad(cf, scenarioParameters().key(&ScenarioSpec::removeStructures).at(findScenario(cf, in.scenario)),
                "[...]", "only terrain cases (with [terrain]) have structures to remove");
        sc.fluids = readFluids(cf, sc.materials, sc.config, grainsOnly);
        sc.rigids = readRigidParts(cf, sc.config);
        for (std::size_t i = 0; i < sc.rigids.size(); ++i)
            if (std::isfinite(sc.rigids[i].liftedAt) && !sc.fluids.empty())
                bad(cf, rigidParameters().key(&RigidSpec::liftedAt).at(i), fmt::format("{}", sc.rigids[i].liftedAt),
                    "inf in a case with [[fluid]]: only the grains can have a wall part lifted");
    }
    sc.grains = readGrainCase(cf, sc.config);
    guardSeedCounts(cf, sc);
    if (terrain) addSedimentGrains(cf, seeding, sc);
    outflowParameters().read(cf, sc.outflow, OutflowContext{terrain, sc.config.dim, sc.rigids});
    const std::vector<BasalSpec> basal = basalParameters().readAll(cf);
    const std::vector<int> basalEntry = basalEntryByPart(cf, basal, sc.rigids);
    sc.config.contact.basal_by_part = basalLawsByPart(basal, basalEntry);
    sc.grains.dem.wall_by_part = grainWallFrictionByPart(basal, basalEntry, sc.grains.dem.wall);

    // Velocity scale: free fall from the highest fluid point to the lowest point of the
    // case, plus the initial kinetic energy, heights measured against gravity.
    const Vec3 g = sc.config.gravity;
    const double gNorm = g.norm();
    const Vec3 up = gNorm > 0 ? Vec3(-g / gNorm) : Vec3::UnitZ();
    double top = -std::numeric_limits<double>::infinity(), low = std::numeric_limits<double>::infinity(), v0 = 0;
    for (const auto& b : sc.fluids) {
        for (int corner = 0; corner < 8; ++corner) {
            const Vec3 x((corner & 1 ? b.hi : b.lo).x(), (corner & 2 ? b.hi : b.lo).y(), (corner & 4 ? b.hi : b.lo).z());
            top = std::max(top, x.dot(up));
            low = std::min(low, x.dot(up));
        }
        v0 = std::max(v0, b.velocity.norm());
    }
    for (const auto& f : sc.seeded)
        for (const Vec3& x : f.positions) {
            top = std::max(top, x.dot(up) + 0.5 * sc.config.particle_spacing);
            low = std::min(low, x.dot(up));
        }
    for (const auto& g : sc.grains.blocks)  // grains above the fluid fall as far
        for (int corner = 0; corner < 8; ++corner) {
            const auto& b = g.block;
            const Vec3 x((corner & 1 ? b.hi : b.lo).x(), (corner & 2 ? b.hi : b.lo).y(), (corner & 4 ? b.hi : b.lo).z());
            top = std::max(top, x.dot(up));
            v0 = std::max(v0, b.velocity.norm());
        }
    for (const auto& r : sc.rigids)
        for (const Vec3& x : r.surface.nodes) low = std::min(low, x.dot(up));
    sc.fallHeight = top - low;
    const std::string velocityScale = run.key(&SimulationCase::velocityScale).name();
    if (!cf.has(velocityScale)) {
        sc.velocityScale = std::sqrt(2.0 * gNorm * sc.fallHeight + v0 * v0);
        if (!(sc.velocityScale > 0))
            throw InputError(fmt::format("{}: no gravity and no initial velocity: set {} (m/s)", cf.file().string(),
                                         velocityScale));
    }
    const Key c0 = materialParameters().key(&solver::MaterialParams::c0);
    for (std::size_t i = 0; i < sc.materials.size(); ++i) {
        auto& m = sc.materials[i];
        const double least = 10.0 * sc.velocityScale;
        if (!cf.has(c0.at(i))) m.c0 = least;
        if (m.c0 < least * (1 - 1e-12))
            bad(cf, c0.at(i), fmt::format("{}", m.c0),
                fmt::format("below 10 x the velocity scale {:.4g} m/s ({}): material '{}' needs c0 >= {:.4g} m/s for "
                            "the weakly compressible run to stay within about 1% density error",
                            sc.velocityScale,
                            cf.has(velocityScale) ? velocityScale
                                                  : fmt::format("free fall sqrt(2 g H) over H = {:.4g} m", sc.fallHeight),
                            m.name, least));
    }

    // The checkpoint guard: every declared key the run's physics depends on, and the walls.
    sc.fingerprint = geometryParameters().fingerprint(sc.config) + numericsParameters().fingerprint(sc.config) + run.fingerprint(sc) +
                     outflowParameters().fingerprint(sc.outflow);
    for (std::size_t i = 0; i < sc.materials.size(); ++i)
        sc.fingerprint += materialParameters().fingerprint(sc.materials[i], i);
    for (std::size_t i = 0; i < sc.fluids.size(); ++i) sc.fingerprint += fluidParameters().fingerprint(sc.fluids[i], i);
    for (std::size_t i = 0; i < basal.size(); ++i) sc.fingerprint += basalParameters().fingerprint(basal[i], i);
    if (terrain) sc.fingerprint += seedingParameters().fingerprint(seeding);
    sc.fingerprint += sc.grains.fingerprint;
    for (const auto& r : sc.rigids) {
        sc.fingerprint += fmt::format("{} '{}'={}:{} triangles:geometry {:016x}", r.key, r.name, r.type,
                                      r.surface.triangles.size(), geometryDigest(r.surface));
        if (std::isfinite(r.liftedAt)) sc.fingerprint += fmt::format(":lifted_at={:.17g}", r.liftedAt);
        if (r.surface.spinning())
            sc.fingerprint += fmt::format(":spin={:.17g},{:.17g},{:.17g}", r.surface.spinOmega.x(),
                                          r.surface.spinOmega.y(), r.surface.spinOmega.z());
        sc.fingerprint += "\n";
    }
    return sc;
}

namespace {
// The drums of a case, binned once: keeps(x, c) is false when x lies outside a drum or
// within c (<= reach) of its wall.
class DrumClip {
public:
    DrumClip(const SimulationCase& sc, double reach) {
        for (const auto& r : sc.rigids)
            if (r.clipsBlocks) drums_.push_back({&r, solver::RigidSurface(r.surface, reach, r.key)});
    }
    bool keeps(const Vec3& x, double clearance) const {
        for (const auto& [r, surface] : drums_) {
            if (r->forbidden(x)) return false;
            bool near = false;
            surface.forEachPartHit(x, clearance, [&](const solver::SurfaceHit& h) { near = near || h.distance < clearance; });
            if (near) return false;
        }
        return true;
    }

private:
    std::vector<std::pair<const RigidPart*, solver::RigidSurface>> drums_;
};
}  // namespace

solver::Solver buildSolver(const SimulationCase& sc, bool fillParticles) {
    solver::Solver s(sc.config, sc.materials);
    for (const auto& r : sc.rigids) s.addWalls(r.surface, fmt::format("{}: {} '{}'", sc.file, r.key, r.name));
    if (!fillParticles) return s;

    solver::Particles& P = s.particles();
    const double L0 = sc.config.particle_spacing, gNorm = sc.config.gravity.norm();
    const Vec3 up = gNorm > 0 ? Vec3(-sc.config.gravity / gNorm) : Vec3::UnitZ();
    std::vector<std::size_t> blockStart;
    const DrumClip drums(sc, L0);
    for (const auto& b : sc.fluids) {
        blockStart.push_back(P.size());
        const auto& mat = sc.materials[b.material];
        const std::size_t first = P.size();
        solver::Particles fill;
        solver::fillBox(fill, b.lo, b.hi, L0, sc.config.dim, b.material, mat);
        // A cylinder keeps the lattice points inside its radius: their cells then fill its
        // cross-section's area to within the lattice's staircase.
        const Vec3 axis = 0.5 * (b.lo + b.hi);
        const double radius = 0.5 * std::min(b.hi.x() - b.lo.x(), b.hi.y() - b.lo.y());
        auto inShape = [&](const Vec3& x) { return b.shape != "cylinder" || std::hypot(x.x() - axis.x(), x.y() - axis.y()) < radius; };
        for (std::size_t i = 0; i < fill.size(); ++i)  // drums take only what lies inside them
            if (inShape(fill.x[i]) && drums.keeps(fill.x[i], 0.5 * L0))
                P.add(fill.x[i], fill.v[i], fill.m[i], fill.rho[i], fill.material[i]);
        double top = -std::numeric_limits<double>::infinity();
        for (std::size_t i = first; i < P.size(); ++i) top = std::max(top, P.x[i].dot(up) + 0.5 * L0);
        for (std::size_t i = first; i < P.size(); ++i) P.v[i] = b.velocity;
        if (b.hydrostatic) solver::setHydrostatic(P, first, P.size(), mat, gNorm, up, top);
    }
    std::vector<std::string> blockKey;
    for (const auto& b : sc.fluids) blockKey.push_back(b.key);
    for (const auto& f : sc.seeded) {
        blockStart.push_back(P.size());
        blockKey.push_back(f.key);
        addSeededFluid(P, f, sc.materials[f.material], L0, gNorm);
    }
    blockStart.push_back(P.size());
    auto blockOf = [&](std::size_t i) {
        std::size_t k = 0;
        while (blockStart[k + 1] <= i) ++k;
        return blockKey[k];
    };

    // Overlap: every particle at least L0/2 in front of every wall (the fill keeps L0/2
    // from a block's faces, so a block touching a wall passes), and none deep inside a
    // closed obstacle or outside an open tank.
    const double clearance = 0.5 * L0 * (1 - 1e-6);
    for (const auto& r : sc.rigids) {
        const solver::RigidSurface surface(r.surface, 2 * L0, r.key);
        for (std::size_t i = 0; i < P.size(); ++i) {
            double worst = std::numeric_limits<double>::infinity();
            surface.forEachPartHit(P.x[i], 2 * L0, [&](const solver::SurfaceHit& h) { worst = std::min(worst, h.distance); });
            const bool deep = r.forbidden && r.forbidden(P.x[i]);
            if (worst < clearance || deep)
                throw InputError(fmt::format(
                    "{}: {} overlaps {} '{}' ({}): its particle at {} is {}; fluid blocks must stay clear of walls by "
                    "L0/2 = {} m (their faces may touch a wall)",
                    sc.file, blockOf(i), r.key, r.name, r.type, text(P.x[i]),
                    deep || worst < 0 ? "behind the wall" : fmt::format("only {:.3g} m from the wall", worst), 0.5 * L0));
        }
    }
    return s;
}

std::unique_ptr<solver::CoupledSolver> buildCoupledSolver(const SimulationCase& sc, bool fillParticles) {
    namespace dem = solver::dem;
    const GrainCase& gc = sc.grains;
    std::vector<dem::GrainMaterial> materials = gc.materials;
    if (materials.empty()) materials.emplace_back();  // the stepper wants one; no grains use it
    dem::DemStepper stepper(gc.dem, materials);
    if (!gc.empty())
        for (const auto& r : sc.rigids) stepper.addWalls(r.surface, fmt::format("{}: {} '{}'", sc.file, r.key, r.name));
    if (fillParticles && !gc.empty()) {
        dem::Grains& G = stepper.grains();
        std::vector<std::size_t> start;
        double rMax = 0.0;
        for (const auto& g : gc.blocks) rMax = std::max(rMax, g.block.sizes.largest());
        const DrumClip drums(sc, 2.0 * rMax);
        for (const auto& g : gc.blocks) {
            start.push_back(G.size());
            dem::Grains fill;
            dem::fillPacked(fill, g.block, fmt::format("{}: {}", sc.file, g.key));
            for (std::size_t i = 0; i < fill.size(); ++i)  // drums take only what lies inside them
                if (drums.keeps(fill.x[i], fill.radius[i]))
                    G.add(fill.x[i], fill.v[i], fill.radius[i], g.block.density, fill.material[i]);
        }
        std::vector<std::string> keys;
        for (const auto& g : gc.blocks) keys.push_back(g.key);
        for (const auto& g : gc.seeded) {
            start.push_back(G.size());
            keys.push_back(g.key);
            const double density = gc.materials.at(g.material).density;
            for (std::size_t i = 0; i < g.centres.size(); ++i)
                G.add(g.centres[i], solver::Vec3::Zero(), g.radii[i], density, g.material);
        }
        start.push_back(G.size());
        for (const auto& r : sc.rigids) {  // every grain in front of every wall, none deep inside
            const double reach = 2.0 * G.maxRadius();
            const solver::RigidSurface surface(r.surface, reach, r.key);
            for (std::size_t b = 0; b + 1 < start.size(); ++b)
                for (std::size_t i = start[b]; i < start[b + 1]; ++i) {
                    double worst = std::numeric_limits<double>::infinity();
                    surface.forEachPartHit(G.x[i], reach, [&](const solver::SurfaceHit& h) { worst = std::min(worst, h.distance); });
                    const bool deep = r.forbidden && r.forbidden(G.x[i]);
                    if (worst < G.radius[i] * (1 - 1e-9) || deep)
                        throw InputError(fmt::format("{}: {} overlaps {} '{}' ({}): its grain at {} (radius {} m) is {}; "
                                                     "grains must lie wholly in front of the walls",
                                                     sc.file, keys[b], r.key, r.name, r.type, text(G.x[i]),
                                                     G.radius[i],
                                                     deep || worst < 0 ? "behind the wall"
                                                                       : fmt::format("only {:.3g} m from it", worst)));
                }
        }
    }
    auto run = std::make_unique<solver::CoupledSolver>(buildSolver(sc, fillParticles), std::move(stepper), gc.coupling);
    if (const auto outflow = outflowBoundary(sc)) {
        run->setOutflow(outflow);
        // Nothing may start outside (it would be outflow at once): checked before any output.
        if (fillParticles) {
            using R = SimulationCase::OutflowRule;
            const auto& keys = outflowParameters();
            const std::string remedy =
                fmt::format("move it inside the model or widen the boundary ({} \"{}\", {}, {})",
                            keys.key(&R::part).name(), sc.outflow.part, keys.key(&R::box).name(),
                            keys.key(&R::depth).name());
            solver::requireInside(*outflow, run->sph().particles().x, run->sph().particles().id,
                                  sc.file + ": fluid particle", remedy);
            solver::requireInside(*outflow, run->dem().grains().x, run->dem().grains().id, sc.file + ": grain",
                                  remedy);
        }
    }
    return run;
}

}  // namespace sabo
