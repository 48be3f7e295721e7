#include "pipeline/SimulateSetup.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include "pipeline/SimulateGeometry.hpp"
#include "pipeline/TerrainSimulate.hpp"
#include "solver/core/HydrostaticStart.hpp"
#include "solver/core/ParticleFill.hpp"
#include "solver/walls/RigidSurface.hpp"
#include "core/Error.hpp"

namespace sabo {

using solver::Vec3;

namespace {

Vec3 vec(const CaseFile& cf, const std::string& key) {
    const auto v = cf.numbers(key);
    return {v[0], v[1], v[2]};
}

std::string text(const Vec3& v) { return fmt::format("[{}, {}, {}]", v.x(), v.y(), v.z()); }

[[noreturn]] void bad(const CaseFile& cf, const std::string& key, const std::string& value, const std::string& what) {
    throw InputError(fmt::format("{} = {}: {}", cf.where(key), value, what));
}

void requireKey(const CaseFile& cf, const std::string& key, const std::string& why) {
    if (!cf.has(key)) throw InputError(fmt::format("{}: required key '{}' is missing ({})", cf.file().string(), key, why));
}

solver::SolverConfig readConfig(const CaseFile& cf, double particleSpacing) {
    solver::SolverConfig c;
    c.dim = static_cast<int>(cf.integer("simulate.dimension"));
    c.particle_spacing = particleSpacing;
    c.h_over_L0 = cf.number("simulate.h_over_L0");
    c.kernel = cf.string("simulate.kernel") == "wendland_c2" ? solver::KernelType::WendlandC2
                                                             : solver::KernelType::CubicSpline;
    c.gravity = vec(cf, "simulate.gravity");
    if (c.dim == 2 && c.gravity.y() != 0.0)
        bad(cf, "simulate.gravity", text(c.gravity), "the y component must be 0 in a 2D (x-z plane) run");
    c.cfl = cf.number("simulate.cfl");
    if (auto d = cf.optionalNumber("simulate.dt_max")) c.dt_max = *d;
    c.av_alpha = cf.number("simulate.av_alpha");
    c.av_beta = cf.number("simulate.av_beta");
    c.delta_sph = cf.number("simulate.delta_sph");
    c.density_floor = cf.boolean("simulate.density_floor");
    c.reorder_interval = static_cast<int>(cf.integer("simulate.reorder_interval"));
    c.contact.penalty_alpha = cf.number("simulate.contact.penalty_alpha");
    c.contact.sofscl = cf.number("simulate.contact.sofscl");
    c.contact.friction = cf.number("simulate.contact.friction");
    c.contact.friction_weakened = cf.number("simulate.contact.friction_weakened");
    c.contact.friction_weakening_speed = cf.number("simulate.contact.friction_weakening_speed");
    c.contact.damping_ratio = cf.number("simulate.contact.damping_ratio");
    c.contact.no_slip = cf.boolean("simulate.contact.no_slip");
    c.validate(cf.file().string() + ": simulate");
    return c;
}

// Materials without c0 (it depends on the velocity scale, known once fluids and walls are).
std::vector<solver::MaterialParams> readMaterials(const CaseFile& cf) {
    const std::size_t n = cf.count("material");
    if (n == 0) throw InputError(cf.file().string() + ": no [[material]] table: simulate needs at least one material");
    std::vector<solver::MaterialParams> out;
    std::set<std::string> names;
    for (std::size_t i = 0; i < n; ++i) {
        const std::string k = fmt::format("material[{}].", i);
        solver::MaterialParams m;
        m.name = cf.string(k + "name");
        if (!names.insert(m.name).second) bad(cf, k + "name", '"' + m.name + '"', "a material of that name exists already");
        const std::string model = cf.string(k + "model");
        m.model = model == "meph" ? solver::MaterialModel::ElasticPlasticHydro : solver::MaterialModel::Null;
        m.rho0 = cf.number(k + "rho0");
        m.gamma = cf.number(k + "gamma");
        m.p_cut = cf.number(k + "p_cut");
        m.mu = cf.number(k + "mu");
        m.tau_y = cf.number(k + "tau_y");
        m.papanastasiou_m = cf.number(k + "papanastasiou_m");
        m.mu_max = cf.number(k + "mu_max");
        m.shear_modulus = cf.number(k + "shear_modulus");
        m.yield_stress = cf.number(k + "yield_stress");
        m.hardening_modulus = cf.number(k + "hardening_modulus");
        // Keys of another model are mistakes, not silently ignored settings.
        auto onlyFor = [&](const char* key, const char* forModel) {
            if (cf.has(k + key) && model != forModel)
                bad(cf, k + key, fmt::format("{}", cf.number(k + key)),
                    fmt::format("only used by model = \"{}\" (this material is \"{}\")", forModel, model));
        };
        for (const char* key : {"tau_y", "papanastasiou_m", "mu_max"}) onlyFor(key, "bingham");
        for (const char* key : {"shear_modulus", "yield_stress", "hardening_modulus"}) onlyFor(key, "meph");
        if (model == "meph" && !(m.shear_modulus > 0))
            bad(cf, k + "shear_modulus", fmt::format("{}", m.shear_modulus), "must be > 0 for model = \"meph\"");
        if (model == "bingham" && !(m.mu_max >= m.mu))
            bad(cf, k + "mu_max", fmt::format("{}", m.mu_max), fmt::format("must be >= mu ({})", m.mu));
        out.push_back(m);
    }
    return out;
}

std::vector<FluidBlock> readFluids(const CaseFile& cf, const std::vector<solver::MaterialParams>& materials,
                                   const solver::SolverConfig& c) {
    const std::size_t n = cf.count("fluid");
    if (n == 0) throw InputError(cf.file().string() + ": no [[fluid]] table: simulate needs at least one fluid block");
    std::vector<FluidBlock> out;
    const double L0 = c.particle_spacing;
    for (std::size_t i = 0; i < n; ++i) {
        FluidBlock b;
        b.key = fmt::format("fluid[{}]", i);
        const std::string name = cf.string(b.key + ".material");
        auto it = std::find_if(materials.begin(), materials.end(), [&](const auto& m) { return m.name == name; });
        if (it == materials.end()) {
            std::string have;
            for (const auto& m : materials) have += (have.empty() ? "" : ", ") + m.name;
            bad(cf, b.key + ".material", '"' + name + '"', fmt::format("unknown material (defined: {})", have));
        }
        b.material = static_cast<int>(it - materials.begin());
        b.lo = vec(cf, b.key + ".min");
        b.hi = vec(cf, b.key + ".max");
        b.velocity = vec(cf, b.key + ".velocity");
        b.hydrostatic = cf.boolean(b.key + ".hydrostatic");
        if (c.dim == 2) {
            b.lo.y() = b.hi.y() = 0.0;
            if (b.velocity.y() != 0.0)
                bad(cf, b.key + ".velocity", text(b.velocity), "the y component must be 0 in a 2D run");
        }
        for (int k = 0; k < 3; ++k) {
            if (c.dim == 2 && k == 1) continue;
            const char axis = "xyz"[k];
            const double extent = b.hi[k] - b.lo[k];
            if (!(extent > 0))
                bad(cf, b.key + ".max", text(b.hi), fmt::format("must exceed {}.min {} in {}", b.key, text(b.lo), axis));
            if (L0 > extent * (1 + 1e-9))
                bad(cf, "simulate.particle_spacing", fmt::format("{}", L0),
                    fmt::format("larger than the fluid domain: {} is only {} m across in {}", b.key, extent, axis));
            const double cells = extent / L0;
            if (std::abs(cells - std::round(cells)) > 1e-6)
                spdlog::warn("{}: {} is {} m across in {}, not a multiple of L0 = {} m: it is filled with {} layers "
                             "({} m)",
                             cf.where(b.key), b.key, extent, axis, L0, std::lround(cells), std::lround(cells) * L0);
        }
        out.push_back(b);
    }
    return out;
}

std::vector<RigidPart> readRigids(const CaseFile& cf, const solver::SolverConfig& c) {
    std::vector<RigidPart> out;
    std::set<std::string> names;
    const int dim = c.dim;
    const double L0 = c.particle_spacing;
    for (std::size_t i = 0; i < cf.count("rigid"); ++i) {
        RigidPart r;
        r.key = fmt::format("rigid[{}]", i);
        r.name = cf.string(r.key + ".name");
        r.type = cf.string(r.key + ".type");
        if (!names.insert(r.name).second)
            bad(cf, r.key + ".name", '"' + r.name + '"', "a rigid part of that name exists already");
        const std::string why = fmt::format("type = \"{}\" needs it", r.type);
        if (r.type == "open_tank" || r.type == "box") {
            requireKey(cf, r.key + ".min", why);
            requireKey(cf, r.key + ".max", why);
            Vec3 lo = vec(cf, r.key + ".min"), hi = vec(cf, r.key + ".max");
            if (dim == 2) lo.y() = -L0, hi.y() = L0;  // plane walls span the particle plane y = 0
            for (int k = 0; k < 3; ++k)
                if (!(hi[k] > lo[k]))
                    bad(cf, r.key + ".max", text(vec(cf, r.key + ".max")),
                        fmt::format("must exceed {}.min in {}", r.key, "xyz"[k]));
            if (r.type == "open_tank") {
                r.surface = solver::openBox(lo, hi, dim, r.name + ".");
                r.forbidden = [lo, hi, dim](const Vec3& x) {
                    return x.x() < lo.x() || x.x() > hi.x() || x.z() < lo.z() ||
                           (dim == 3 && (x.y() < lo.y() || x.y() > hi.y()));
                };
            } else {
                r.surface = closedBox(lo, hi, dim, r.name);
                r.forbidden = [lo, hi, dim](const Vec3& x) {
                    return x.x() > lo.x() && x.x() < hi.x() && x.z() > lo.z() && x.z() < hi.z() &&
                           (dim == 2 || (x.y() > lo.y() && x.y() < hi.y()));
                };
            }
        } else if (r.type == "cylinder" || r.type == "drum") {
            for (const char* k : {".center", ".radius", ".height"}) requireKey(cf, r.key + k, why);
            const char axis = cf.string(r.key + ".axis")[0];
            if (dim == 2 && axis != 'y')
                bad(cf, r.key + ".axis", fmt::format("\"{}\"", axis), "a 2D (x-z plane) run needs axis = \"y\"");
            Vec3 base = vec(cf, r.key + ".center");
            const double radius = cf.number(r.key + ".radius");
            double height = cf.number(r.key + ".height");
            if (dim == 2) base.y() = -L0, height = 2 * L0;
            // Facets about L0 long: the polygon then deviates from the circle by < L0/8.
            const int segments = std::max(12, int(std::ceil(2 * 3.141592653589793 * radius / L0)));
            r.surface = closedCylinder(base, axis, radius, height, segments, dim, r.name);
            const int k = axis == 'x' ? 0 : axis == 'y' ? 1 : 2;
            const bool drum = r.type == "drum";
            if (drum)  // the inside is the particles' side: turn the normals inwards
                for (auto& t : r.surface.triangles) std::swap(t[1], t[2]);
            r.forbidden = [base, radius, height, k, dim, drum](const Vec3& x) {
                Vec3 d = x - base;
                const double along = d[k];
                d[k] = 0.0;
                const bool inside = d.norm() < radius && (dim == 2 || (along > 0 && along < height));
                return drum ? !inside : inside;
            };
            r.clipsBlocks = drum;
            const Vec3 omega = vec(cf, r.key + ".angular_velocity");
            if (omega.squaredNorm() > 0.0) {
                if (std::abs(omega.dot(Vec3::Unit(k))) < omega.norm() * (1 - 1e-12))
                    bad(cf, r.key + ".angular_velocity", text(omega),
                        fmt::format("must lie along the part's axis ({}): only a spin about its own axis leaves the "
                                    "surface in place",
                                    axis));
                r.surface.spinCenter = base;
                r.surface.spinOmega = omega;
            }
        } else {  // mesh
            requireKey(cf, r.key + ".file", why);
            requireKey(cf, r.key + ".group", why);
            r.surface = meshGroup(cf.path(r.key + ".file"), cf.string(r.key + ".group"), r.name,
                                  cf.where(r.key + ".file"));
        }
        if (!r.clipsBlocks && r.type != "cylinder" && vec(cf, r.key + ".angular_velocity").squaredNorm() > 0.0)
            bad(cf, r.key + ".angular_velocity", text(vec(cf, r.key + ".angular_velocity")),
                fmt::format("only a cylinder or drum can spin (this part is a {})", r.type));
        out.push_back(std::move(r));
    }
    return out;
}

// simulate.outflow_*: terrain cases default to the terrain's footprint and a 10 m net below
// its lowest point (their flow runs off the mapped area); generic cases have none unless set.
SimulationCase::OutflowRule readOutflow(const CaseFile& cf, const SimulationCase& sc, bool terrain) {
    SimulationCase::OutflowRule r;
    r.part = cf.has("simulate.outflow_part") ? cf.string("simulate.outflow_part") : terrain ? "terrain" : "";
    if (!r.part.empty()) {
        std::vector<std::string> names;
        bool found = false;
        for (const auto& rigid : sc.rigids)
            for (std::size_t p = 0; p < rigid.surface.partNames.size(); ++p) {
                names.push_back(rigid.surface.partNames[p]);
                if (names.back() != r.part) continue;
                found = true;
                if (solver::PlanFootprint(rigid.surface, int(p)).empty())
                    bad(cf, "simulate.outflow_part", fmt::format("\"{}\"", r.part),
                        "this part covers no area seen from above (a vertical wall): name a floor or terrain");
            }
        if (!found)
            bad(cf, "simulate.outflow_part", fmt::format("\"{}\"", r.part),
                fmt::format("no wall part of that name (parts: {}); \"\" for none",
                            names.empty() ? "none" : fmt::format("{}", fmt::join(names, ", "))));
    }
    if (cf.has("simulate.outflow_box")) {
        const auto v = cf.numbers("simulate.outflow_box");
        for (int k = 0; k < 3; ++k)
            if (!(v[k] < v[k + 3]) && !(k == 1 && sc.config.dim == 2))
                bad(cf, "simulate.outflow_box", fmt::format("[{}]", fmt::join(v, ", ")),
                    "expected [xmin, ymin, zmin, xmax, ymax, zmax] with each min < its max");
        r.box = std::array<double, 6>{v[0], v[1], v[2], v[3], v[4], v[5]};
    }
    if (cf.has("simulate.outflow_depth")) r.depth = cf.number("simulate.outflow_depth");
    else if (terrain) r.depth = 10.0;
    if (std::isfinite(r.depth) && sc.rigids.empty())
        bad(cf, "simulate.outflow_depth", fmt::format("{}", r.depth), "measured from the lowest wall node: the case has no walls");
    return r;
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

SimulationCase readSimulationCase(const CaseFile& cf, const SimulationInputs& in) {
    cf.requireTable("simulate", "`pipeline simulate` needs [simulate] with particle_spacing and end_time");
    const bool terrain = isTerrainCase(cf);
    if (!terrain) requireKey(cf, "simulate.particle_spacing", "the initial particle spacing L0, m");
    else if (cf.has("simulate.particle_spacing"))
        bad(cf, "simulate.particle_spacing", fmt::format("{}", cf.number("simulate.particle_spacing")),
            "a terrain case (one with [terrain]) seeds its slurry at seeding.particle_spacing; set that instead");
    requireKey(cf, "simulate.end_time", "the simulated time to run, s");
    SimulationCase sc;
    sc.file = cf.file().string();
    sc.config = readConfig(cf, cf.number(terrain ? "seeding.particle_spacing" : "simulate.particle_spacing"));
    sc.materials = readMaterials(cf);
    if (terrain) {
        readTerrainCase(cf, in, sc);
    } else {
        if (!in.scenario.empty() && !cf.strings(fmt::format("scenario[{}].remove_structures", findScenario(cf, in.scenario))).empty())
            bad(cf, fmt::format("scenario[{}].remove_structures", findScenario(cf, in.scenario)), "[...]",
                "only terrain cases (with [terrain]) have structures to remove");
        sc.fluids = readFluids(cf, sc.materials, sc.config);
        sc.rigids = readRigids(cf, sc.config);
    }
    sc.grains = readGrainCase(cf, sc.config.dim, sc.config.gravity);
    if (terrain) addSedimentGrains(cf, sc);
    sc.endTime = cf.number("simulate.end_time");
    sc.outputInterval = cf.optionalNumber("simulate.output_interval").value_or(sc.endTime / 50.0);
    sc.probeInterval = cf.optionalNumber("simulate.probe_interval").value_or(sc.outputInterval / 10.0);
    sc.checkpointInterval = cf.optionalNumber("simulate.checkpoint_interval").value_or(sc.outputInterval);
    sc.threads = static_cast<int>(cf.integer("simulate.threads"));
    sc.rest = {cf.boolean("simulate.stop_at_rest"), cf.number("simulate.rest_speed"),
               cf.number("simulate.rest_mass_fraction"), cf.number("simulate.rest_duration")};
    sc.outflow = readOutflow(cf, sc, terrain);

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
    if (cf.has("simulate.velocity_scale")) {
        sc.velocityScale = cf.number("simulate.velocity_scale");
    } else {
        sc.velocityScale = std::sqrt(2.0 * gNorm * sc.fallHeight + v0 * v0);
        if (!(sc.velocityScale > 0))
            throw InputError(fmt::format("{}: no gravity and no initial velocity: set simulate.velocity_scale (m/s)",
                                         cf.file().string()));
    }
    for (std::size_t i = 0; i < sc.materials.size(); ++i) {
        const std::string key = fmt::format("material[{}].c0", i);
        auto& m = sc.materials[i];
        const double least = 10.0 * sc.velocityScale;
        m.c0 = cf.optionalNumber(key).value_or(least);
        if (m.c0 < least * (1 - 1e-12))
            bad(cf, key, fmt::format("{}", m.c0),
                fmt::format("below 10 x the velocity scale {:.4g} m/s ({}): material '{}' needs c0 >= {:.4g} m/s for "
                            "the weakly compressible run to stay within about 1% density error",
                            sc.velocityScale,
                            cf.has("simulate.velocity_scale")
                                ? "simulate.velocity_scale"
                                : fmt::format("free fall sqrt(2 g H) over H = {:.4g} m", sc.fallHeight),
                            m.name, least));
        m.validate(fmt::format("{}: material[{}] '{}'", cf.file().string(), i, m.name));
    }
    return sc;
}

std::string SimulationCase::fingerprint() const {
    const auto& c = config;
    std::string f = fmt::format("dim={} L0={:.17g} h/L0={:.17g} kernel={} g={:.17g},{:.17g},{:.17g} cfl={:.17g} "
                                "dtmax={:.17g} av={:.17g},{:.17g} delta={:.17g} reorder={} contact={:.17g},{:.17g},"
                                "{:.17g},{:.17g}",
                                c.dim, c.particle_spacing, c.h_over_L0, int(c.kernel), c.gravity.x(), c.gravity.y(),
                                c.gravity.z(), c.cfl, c.dt_max, c.av_alpha, c.av_beta, c.delta_sph, c.reorder_interval,
                                c.contact.penalty_alpha, c.contact.sofscl, c.contact.friction, c.contact.damping_ratio);
    if (c.contact.no_slip) f += " no_slip";
    // Only when on, so checkpoints of constant-mu runs still resume.
    if (std::isfinite(c.contact.friction_weakening_speed))
        f += fmt::format(" friction_weakening={:.17g},{:.17g}", c.contact.friction_weakened,
                         c.contact.friction_weakening_speed);
    if (!c.density_floor) f += " no_density_floor";
    if (outflow.active())
        f += fmt::format(" outflow={}:{}:{:.17g}", outflow.part,
                         outflow.box ? fmt::format("{:.17g}", fmt::join(*outflow.box, ",")) : "", outflow.depth);
    for (const auto& m : materials)
        f += fmt::format(" material={}:{}:{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},"
                         "{:.17g},{:.17g}",
                         m.name, int(m.model), m.rho0, m.c0, m.gamma, m.p_cut, m.mu, m.tau_y, m.papanastasiou_m,
                         m.mu_max, m.shear_modulus, m.yield_stress, m.hardening_modulus);
    for (const auto& r : rigids) {
        f += fmt::format(" rigid={}:{}:{}", r.name, r.type, r.surface.triangles.size());
        if (r.surface.spinning())
            f += fmt::format(":spin={:.17g},{:.17g},{:.17g}", r.surface.spinOmega.x(), r.surface.spinOmega.y(),
                             r.surface.spinOmega.z());
    }
    return f + grains.fingerprint();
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
        for (std::size_t i = 0; i < fill.size(); ++i)  // drums take only what lies inside them
            if (drums.keeps(fill.x[i], 0.5 * L0)) P.add(fill.x[i], fill.v[i], fill.m[i], fill.rho[i], fill.material[i]);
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
            const std::string remedy = fmt::format("move it inside the model or widen the boundary (simulate.outflow_part "
                                                   "\"{}\", outflow_box, outflow_depth)",
                                                   sc.outflow.part);
            solver::requireInside(*outflow, run->sph().particles().x, run->sph().particles().id,
                                  sc.file + ": fluid particle", remedy);
            solver::requireInside(*outflow, run->dem().grains().x, run->dem().grains().id, sc.file + ": grain",
                                  remedy);
        }
    }
    return run;
}

}  // namespace sabo
