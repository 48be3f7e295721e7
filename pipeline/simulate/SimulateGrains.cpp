#include "pipeline/simulate/SimulateGrains.hpp"

#include <algorithm>
#include <limits>
#include <set>

#include <fmt/format.h>

#include "core/Error.hpp"

namespace sabo {

using solver::Vec3;
namespace dem = solver::dem;

std::vector<ParamSpec> grainParameters() {
    using T = ParamType;
    const double inf = std::numeric_limits<double>::infinity();
    const dem::GrainMaterial gm;
    const dem::DemParams dp;
    const solver::CouplingParams cp;
    const char* runWide = " Run-wide (LS-DYNA *CONTROL_DISCRETE_ELEMENT): every grain material must give the same value.";
    return {
        // [[grain_material]]
        {.key = "grain_material[].name", .type = T::String, .required = true,
         .doc = "Name the [[grains]] blocks refer to (unique)."},
        {.key = "grain_material[].density", .type = T::Number, .unit = "kg/m3", .defaultValue = gm.density, .min = 0,
         .max = inf, .minExclusive = true, .doc = "Grain density."},
        {.key = "grain_material[].youngs_modulus", .type = T::Number, .unit = "Pa", .defaultValue = gm.youngs_modulus,
         .min = 0, .max = inf, .minExclusive = true,
         .doc = "Young's modulus E; with poisson it gives the bulk modulus K = E / (3 (1 - 2 nu)) that NORMK scales "
                "(PHYSICS.md 3)."},
        {.key = "grain_material[].poisson", .type = T::Number, .defaultValue = gm.poisson, .min = 0, .max = 0.4999,
         .doc = "Poisson's ratio nu, [0, 0.5)."},
        {.key = "grain_material[].bulk_modulus", .type = T::Number, .unit = "Pa", .defaultText = "from youngs_modulus",
         .min = 0, .max = inf, .minExclusive = true,
         .doc = "Bulk modulus K directly (then E = 3 K (1 - 2 nu)); do not set youngs_modulus with it."},
        {.key = "grain_material[].normk", .type = T::Number, .defaultValue = dp.normk, .min = 0, .max = inf,
         .minExclusive = true,
         .doc = std::string("NORMK: grain-grain normal stiffness K_n = NORMK K_k R_k K_l R_l / (K_k R_k + K_l R_l).") +
                runWide},
        {.key = "grain_material[].stiffness", .type = T::Number, .unit = "N/m", .defaultText = "from normk", .min = 0,
         .max = inf, .minExclusive = true,
         .doc = std::string("Direct grain-grain normal stiffness K_n (LS-DYNA NORMK < 0; the paper's lab tests: 1e3); "
                            "replaces normk.") + runWide},
        {.key = "grain_material[].sheark", .type = T::Number, .defaultValue = dp.sheark, .min = 0, .max = 10,
         .doc = std::string("SHEARK: tangential stiffness K_s = SHEARK K_n.") + runWide},
        {.key = "grain_material[].ndamp", .type = T::Number, .defaultValue = dp.ndamp, .min = 0, .max = 0.999,
         .doc = std::string("NDAMP: normal damping, fraction of critical (paper 0.7), [0, 1).") + runWide},
        {.key = "grain_material[].tdamp", .type = T::Number, .defaultValue = dp.tdamp, .min = 0, .max = 0.999,
         .doc = std::string("TDAMP: tangential damping, fraction of critical (paper 0.4), [0, 1).") + runWide},
        {.key = "grain_material[].friction", .type = T::Number, .defaultValue = dp.friction, .min = 0, .max = 10,
         .doc = std::string("FRICS: grain-grain Coulomb friction mu_s.") + runWide},
        {.key = "grain_material[].rolling_friction", .type = T::Number, .defaultValue = dp.rolling_friction, .min = 0,
         .max = 1, .doc = std::string("FRICR: grain-grain rolling friction mu_r.") + runWide},
        {.key = "grain_material[].wall_friction", .type = T::Number, .defaultValue = dp.wall.friction, .min = 0,
         .max = 10, .doc = std::string("Grain-wall Coulomb friction (paper DEM-terrain 1.0).") + runWide},
        {.key = "grain_material[].wall_rolling_friction", .type = T::Number, .defaultValue = dp.wall.rolling_friction,
         .min = 0, .max = 1, .doc = std::string("Grain-wall rolling friction.") + runWide},
        {.key = "grain_material[].eta_df", .type = T::Number, .defaultValue = dp.wall.damping, .min = 0, .max = 1,
         .doc = std::string("Grain-wall (DEM-FEM) contact damping eta_df, fraction of critical, normal and "
                            "tangential.") + runWide},
        {.key = "grain_material[].wall_stiffness", .type = T::Number, .unit = "N/m", .defaultText = "penalty rule",
         .min = 0, .max = inf, .minExclusive = true,
         .doc = std::string("Direct grain-wall stiffness K_c; unset: max(alpha K A / l_max, SOFSCL m / dt_c^2, "
                            "dt_c the DEM sub-step, following it down slowly) with the [simulate.contact] penalty_alpha and "
                            "sofscl (PHYSICS.md 5).") + runWide},

        // [[grains]]
        {.key = "grains[].material", .type = T::String, .required = true, .doc = "Name of a [[grain_material]]."},
        {.key = "grains[].min", .type = T::NumberList, .unit = "m", .listSize = 3, .required = true,
         .doc = "Lower corner [x, y, z] of the box the grains fill (wholly inside)."},
        {.key = "grains[].max", .type = T::NumberList, .unit = "m", .listSize = 3, .required = true,
         .doc = "Upper corner of the box."},
        {.key = "grains[].packing", .type = T::Choice, .defaultValue = std::string("lattice"),
         .choices = {"lattice", "random"},
         .doc = "lattice: simple cubic lattice with the spacing that gives the porosity (needs porosity >= 1 - pi/6 "
                "for equal spheres); random: non-overlapping spheres placed at random until the porosity is reached "
                "(jams near 0.62)."},
        {.key = "grains[].porosity", .type = T::Number, .defaultValue = 0.5, .min = 0, .max = 1, .minExclusive = true,
         .doc = "Void fraction of the box, (0, 1)."},
        {.key = "grains[].radius", .type = T::Number, .unit = "m", .defaultText = "(one of radius, radius_min/max, radii)",
         .min = 0, .max = inf, .minExclusive = true, .doc = "One radius for all grains."},
        {.key = "grains[].radius_min", .type = T::Number, .unit = "m", .defaultText = "(with radius_max)", .min = 0,
         .max = inf, .minExclusive = true, .doc = "Radii uniform in [radius_min, radius_max]."},
        {.key = "grains[].radius_max", .type = T::Number, .unit = "m", .defaultText = "(with radius_min)", .min = 0,
         .max = inf, .minExclusive = true, .doc = "Upper end of the uniform radius range."},
        {.key = "grains[].radii", .type = T::NumberList, .unit = "m", .defaultText = "(with fractions)",
         .doc = "Size classes (a grading curve): radii with the volume (mass) fraction of each in `fractions`."},
        {.key = "grains[].fractions", .type = T::NumberList, .defaultText = "(with radii)",
         .doc = "Volume fraction of each class of `radii`, each >= 0, summing to 1."},
        {.key = "grains[].velocity", .type = T::NumberList, .unit = "m/s",
         .defaultValue = std::vector<double>{0.0, 0.0, 0.0}, .listSize = 3, .doc = "Initial velocity."},
        {.key = "grains[].seed", .type = T::Integer, .defaultValue = 1LL, .min = 0, .max = 9.0e18,
         .doc = "Random seed of the radii and (random packing) positions."},

        // [coupling]
        {.key = "coupling.drag", .type = T::Boolean, .defaultValue = cp.forces.drag,
         .doc = "Fluid drag on the grains (Ergun below porosity 0.8, Wen-Yu with Brown-Lawler C_d above; PHYSICS.md 4)."},
        {.key = "coupling.buoyancy", .type = T::Boolean, .defaultValue = cp.forces.buoyancy,
         .doc = "Buoyancy -V grad p on the grains."},
        {.key = "coupling.reaction", .type = T::Boolean, .defaultValue = cp.forces.reaction,
         .doc = "The equal and opposite reaction of drag and buoyancy on the fluid (false: one-way coupling)."},
        {.key = "coupling.sphericity", .type = T::Number, .defaultValue = cp.forces.sphericity, .min = 0, .max = 1,
         .minExclusive = true, .doc = "Grain sphericity phi, (0, 1]: drag uses the effective diameter phi d."},
        {.key = "coupling.smoothing_length", .type = T::Number, .unit = "m",
         .defaultText = "1.5 x the largest grain diameter", .min = 0, .max = inf, .minExclusive = true,
         .doc = "Coupling smoothing length h_c (fluid sampled within 2 h_c of a grain). The porosity counts the grain "
                "itself, so a lone grain sees 1 - d^3 / (6 h_c^3): keep h_c >= 1.5 d."},
        {.key = "coupling.porosity_min", .type = T::Number, .defaultValue = cp.sampling.porosity_min, .min = 0,
         .max = 1, .minExclusive = true, .doc = "Lower clip of the porosity at a grain, (0, 1)."},
        {.key = "coupling.pressure_gradient", .type = T::Choice, .defaultValue = std::string("linear_fit"),
         .choices = {"linear_fit", "shepard_difference", "gated_fit"},
         .doc = "Pressure gradient at a grain: kernel-weighted linear fit (exact for hydrostatics next to a wall), "
                "PHYSICS.md 4's Shepard difference form (misses buoyancy where the kernel is cut: -30 % on a tank "
                "bottom, -67 % on the bed of a layer 3 L0 deep), or the gated fit: the fit where the fluid spans the "
                "grain's kernel (position covariance's least eigenvalue >= 0.25 x its largest, Shepard sum >= 0.5), "
                "the Shepard difference elsewhere (thin sheets and fronts of a few particles, where the fit is "
                "unstable)."},
    };
}

namespace {

Vec3 vec(const CaseFile& cf, const std::string& key) {
    const auto v = cf.numbers(key);
    return {v[0], v[1], v[2]};
}

dem::DemParams contactControls(const CaseFile& cf, const std::string& k) {
    dem::DemParams p;
    p.normk = cf.has(k + "stiffness") ? -cf.number(k + "stiffness") : cf.number(k + "normk");
    p.sheark = cf.number(k + "sheark");
    p.ndamp = cf.number(k + "ndamp");
    p.tdamp = cf.number(k + "tdamp");
    p.friction = cf.number(k + "friction");
    p.rolling_friction = cf.number(k + "rolling_friction");
    p.wall.friction = cf.number(k + "wall_friction");
    p.wall.rolling_friction = cf.number(k + "wall_rolling_friction");
    p.wall.damping = cf.number(k + "eta_df");
    p.wall.stiffness = cf.optionalNumber(k + "wall_stiffness").value_or(0.0);
    return p;
}

std::string controlsText(const dem::DemParams& p) {
    return fmt::format("{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g}", p.normk,
                       p.sheark, p.ndamp, p.tdamp, p.friction, p.rolling_friction, p.wall.friction,
                       p.wall.rolling_friction, p.wall.damping, p.wall.stiffness);
}

}  // namespace

std::vector<std::string> GrainCase::materialNames() const {
    std::vector<std::string> names;
    for (const auto& m : materials) names.push_back(m.name);
    return names;
}

GrainCase readGrainCase(const CaseFile& cf, int dim, const Vec3& gravity) {
    GrainCase gc;
    std::set<std::string> names;
    for (std::size_t i = 0; i < cf.count("grain_material"); ++i) {
        const std::string k = fmt::format("grain_material[{}].", i);
        dem::GrainMaterial m;
        m.name = cf.string(k + "name");
        if (!names.insert(m.name).second)
            bad(cf, k + "name", '"' + m.name + '"', "a grain material of that name exists already");
        m.density = cf.number(k + "density");
        m.poisson = cf.number(k + "poisson");
        m.youngs_modulus = cf.number(k + "youngs_modulus");
        if (cf.has(k + "bulk_modulus")) {
            if (cf.has(k + "youngs_modulus"))
                bad(cf, k + "bulk_modulus", fmt::format("{}", cf.number(k + "bulk_modulus")),
                    "give youngs_modulus or bulk_modulus, not both");
            m.youngs_modulus = 3.0 * cf.number(k + "bulk_modulus") * (1.0 - 2.0 * m.poisson);
        }
        if (cf.has(k + "stiffness") && cf.has(k + "normk"))
            bad(cf, k + "stiffness", fmt::format("{}", cf.number(k + "stiffness")), "give normk or stiffness, not both");
        m.validate(cf.where(k.substr(0, k.size() - 1)));
        const dem::DemParams p = contactControls(cf, k);
        if (i == 0) gc.dem = p;
        else if (controlsText(p) != controlsText(gc.dem))
            bad(cf, k + "name", '"' + m.name + '"',
                "the contact controls (normk/stiffness, sheark, ndamp, tdamp, friction, rolling_friction, wall_*, "
                "eta_df) are run-wide and must equal those of grain_material[0]");
        gc.materials.push_back(m);
    }
    gc.dem.gravity = gravity;
    gc.dem.wall.penalty_alpha = cf.number("simulate.contact.penalty_alpha");
    gc.dem.wall.sofscl = cf.number("simulate.contact.sofscl");
    gc.dem.validate(cf.where("grain_material[0]"));

    for (std::size_t i = 0; i < cf.count("grains"); ++i) {
        GrainBlock g;
        g.key = fmt::format("grains[{}]", i);
        const std::string k = g.key + ".";
        if (dim != 3)
            bad(cf, "simulate.dimension", fmt::format("{}", dim),
                fmt::format("{} needs a 3D run: grains are spheres, and their volume cannot enter a plane-flow "
                            "porosity",
                            g.key));
        const std::string name = cf.string(k + "material");
        auto it = std::find_if(gc.materials.begin(), gc.materials.end(), [&](const auto& m) { return m.name == name; });
        if (it == gc.materials.end()) {
            std::string have;
            for (const auto& m : gc.materials) have += (have.empty() ? "" : ", ") + m.name;
            bad(cf, k + "material", '"' + name + '"',
                fmt::format("unknown grain material (defined: {})", have.empty() ? "none: add a [[grain_material]]" : have));
        }
        dem::PackedBlock& b = g.block;
        b.material = int(it - gc.materials.begin());
        b.density = it->density;
        b.lo = vec(cf, k + "min");
        b.hi = vec(cf, k + "max");
        for (int a = 0; a < 3; ++a)
            if (!(b.hi[a] > b.lo[a]))
                bad(cf, k + "max", fmt::format("[{}, {}, {}]", b.hi.x(), b.hi.y(), b.hi.z()),
                    fmt::format("must exceed {}.min in {}", g.key, "xyz"[a]));
        b.packing = cf.string(k + "packing") == "random" ? dem::Packing::Random : dem::Packing::Lattice;
        b.porosity = cf.number(k + "porosity");
        b.velocity = vec(cf, k + "velocity");
        b.seed = std::uint64_t(cf.integer(k + "seed"));
        const int ways = int(cf.has(k + "radius")) + int(cf.has(k + "radius_min") || cf.has(k + "radius_max")) +
                         int(cf.has(k + "radii") || cf.has(k + "fractions"));
        if (ways != 1)
            throw InputError(fmt::format("{}: give exactly one size distribution: radius, or radius_min and radius_max, "
                                         "or radii with fractions (got {})",
                                         cf.where(g.key), ways));
        if (cf.has(k + "radius")) b.sizes.radii = {cf.number(k + "radius")};
        else if (cf.has(k + "radii")) {
            b.sizes.radii = cf.numbers(k + "radii");
            b.sizes.fractions = cf.has(k + "fractions") ? cf.numbers(k + "fractions") : std::vector<double>{};
            if (b.sizes.radii.size() == 1 && b.sizes.fractions.empty()) b.sizes.fractions = {1.0};
        } else {
            if (!cf.has(k + "radius_min") || !cf.has(k + "radius_max"))
                throw InputError(fmt::format("{}: radius_min and radius_max go together", cf.where(g.key)));
            b.sizes.radiusMin = cf.number(k + "radius_min");
            b.sizes.radiusMax = cf.number(k + "radius_max");
        }
        b.sizes.validate(cf.where(g.key));
        gc.blocks.push_back(g);
    }
    if (!gc.blocks.empty() && gc.materials.empty())
        throw InputError(cf.file().string() + ": [[grains]] without a [[grain_material]]");

    auto& c = gc.coupling;
    c.forces.drag = cf.boolean("coupling.drag");
    c.forces.buoyancy = cf.boolean("coupling.buoyancy");
    c.forces.reaction = cf.boolean("coupling.reaction");
    c.forces.sphericity = cf.number("coupling.sphericity");
    c.smoothing_length = cf.optionalNumber("coupling.smoothing_length").value_or(0.0);
    c.sampling.porosity_min = cf.number("coupling.porosity_min");
    // The schema's choices are exactly the names pressureGradientNamed knows.
    c.sampling.pressure_gradient = solver::coupling::pressureGradientNamed(cf.string("coupling.pressure_gradient")).value();
    c.validate(cf.file().string() + ": coupling");
    return gc;
}

std::string GrainCase::fingerprint() const {
    if (blocks.empty()) return "";
    std::string f = " dem=" + controlsText(dem);
    for (const auto& m : materials)
        f += fmt::format(" grain_material={}:{:.17g},{:.17g},{:.17g}", m.name, m.density, m.youngs_modulus, m.poisson);
    for (const auto& g : blocks) {
        const auto& b = g.block;
        f += fmt::format(" grains={}:{}:{:.17g}:{}:{}", b.material, int(b.packing), b.porosity, b.seed,
                         b.sizes.radii.size());
    }
    f += fmt::format(" coupling={}{}{}:{:.17g},{:.17g},{:.17g},{}", coupling.forces.drag, coupling.forces.buoyancy,
                     coupling.forces.reaction, coupling.forces.sphericity, coupling.smoothing_length,
                     coupling.sampling.porosity_min, int(coupling.sampling.pressure_gradient));
    return f;
}

}  // namespace sabo
