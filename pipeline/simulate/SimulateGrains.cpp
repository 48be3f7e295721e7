#include "pipeline/simulate/SimulateGrains.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <fmt/format.h>

#include "pipeline/simulate/SimulateParameters.hpp"
#include "core/Error.hpp"

namespace sabo {

namespace dem = solver::dem;

namespace {
const double inf = std::numeric_limits<double>::infinity();
const char* runWide = " Run-wide (LS-DYNA *CONTROL_DISCRETE_ELEMENT): every grain material must give the same value.";
}  // namespace

const ParamGroup<GrainMaterialSpec>& grainMaterialParameters() {
    static const auto g = declare<GrainMaterialSpec>("grain_material[]", [](ParamGroup<GrainMaterialSpec>& g) {
        using S = GrainMaterialSpec;
        using M = dem::GrainMaterial;
        using D = dem::DemParams;
        using W = dem::DemWallParams;
        const Key name = g.text("name", in(&S::material, &M::name),
                                {.required = true, .doc = "Name the [[grains]] blocks refer to (unique)."});
        g.number("density", in(&S::material, &M::density),
                 {.unit = "kg/m3", .min = 0, .max = inf, .minExclusive = true, .doc = "Grain density."});
        const Key youngs = g.number(
            "youngs_modulus", in(&S::material, &M::youngs_modulus),
            {.unit = "Pa", .min = 0, .max = inf, .minExclusive = true,
             .doc = "Young's modulus E; with poisson it gives the bulk modulus K = E / (3 (1 - 2 nu)) that NORMK "
                    "scales (docs/physics.md 3)."});
        g.number("poisson", in(&S::material, &M::poisson),
                 {.min = 0, .max = 0.4999, .doc = "Poisson's ratio nu, [0, 0.5)."});
        const Key bulk = g.number(
            "bulk_modulus", &S::bulkModulus,
            {.unit = "Pa", .defaultText = "from youngs_modulus", .min = 0, .max = inf, .minExclusive = true,
             .doc = "Bulk modulus K directly (then E = 3 K (1 - 2 nu)); do not set youngs_modulus with it."});
        const Key normk = g.number(
            "normk", in(&S::contact, &D::normk),
            {.min = 0, .max = inf, .minExclusive = true,
             .doc = std::string("NORMK: grain-grain normal stiffness K_n = NORMK K_k R_k K_l R_l / (K_k R_k + K_l "
                                "R_l).") + runWide});
        const Key stiffness = g.number(
            "stiffness", &S::stiffness,
            {.unit = "N/m", .defaultText = "from normk", .min = 0, .max = inf, .minExclusive = true,
             .doc = std::string("Direct grain-grain normal stiffness K_n (LS-DYNA NORMK < 0; the paper's lab tests: "
                                "1e3); replaces normk.") + runWide});
        const std::vector<Key> controls = {
            normk, stiffness,
            g.number("sheark", in(&S::contact, &D::sheark),
                     {.min = 0, .max = 10, .doc = std::string("SHEARK: tangential stiffness K_s = SHEARK K_n.") + runWide}),
            g.number("ndamp", in(&S::contact, &D::ndamp),
                     {.min = 0, .max = 0.999,
                      .doc = std::string("NDAMP: normal damping, fraction of critical (paper 0.7), [0, 1).") + runWide}),
            g.number("tdamp", in(&S::contact, &D::tdamp),
                     {.min = 0, .max = 0.999,
                      .doc = std::string("TDAMP: tangential damping, fraction of critical (paper 0.4), [0, 1).") +
                             runWide}),
            g.number("friction", in(&S::contact, &D::friction),
                     {.min = 0, .max = 10, .doc = std::string("FRICS: grain-grain Coulomb friction mu_s.") + runWide}),
            g.number("rolling_friction", in(&S::contact, &D::rolling_friction),
                     {.min = 0, .max = 1, .doc = std::string("FRICR: grain-grain rolling friction mu_r.") + runWide}),
            g.number("wall_friction", in(&S::contact, &D::wall, &W::friction),
                     {.min = 0, .max = 10,
                      .doc = std::string("Grain-wall Coulomb friction (paper DEM-terrain 1.0); a [[basal]] "
                                         "entry's grain_friction replaces it on that entry's parts.") + runWide}),
            g.number("wall_rolling_friction", in(&S::contact, &D::wall, &W::rolling_friction),
                     {.min = 0, .max = 1,
                      .doc = std::string("Grain-wall rolling friction; a [[basal]] entry's grain_rolling_friction "
                                         "replaces it on that entry's parts.") + runWide}),
            g.number("eta_df", in(&S::contact, &D::wall, &W::damping),
                     {.min = 0, .max = 1,
                      .doc = std::string("Grain-wall (DEM-FEM) contact damping eta_df, fraction of critical, normal "
                                         "and tangential.") + runWide}),
            g.number("wall_stiffness", in(&S::contact, &D::wall, &W::stiffness),
                     {.unit = "N/m", .defaultText = "penalty rule", .min = 0, .max = inf, .minExclusive = true,
                      .doc = std::string("Direct grain-wall stiffness K_c; unset: max(alpha K A / l_max, SOFSCL m / "
                                         "dt_c^2, dt_c the DEM sub-step, following it down slowly) with the "
                                         "[simulate.contact] penalty_alpha and sofscl (docs/physics.md 5).") + runWide}),
        };
        g.unique(name, "a grain material of that name exists already");
        for (const Key& k : controls)
            g.same(k, "a contact control: run-wide (LS-DYNA *CONTROL_DISCRETE_ELEMENT), it must equal the first grain "
                      "material's");

        g.rule([=](const Check& c, S& m) {
            if (m.bulkModulus) {
                if (c.has(youngs)) c.fail(bulk, "give youngs_modulus or bulk_modulus, not both");
                m.material.youngs_modulus = 3.0 * *m.bulkModulus * (1.0 - 2.0 * m.material.poisson);
            }
            if (m.stiffness) {
                if (c.has(normk)) c.fail(stiffness, "give normk or stiffness, not both");
                m.contact.normk = -*m.stiffness;
            }
        });
    });
    return g;
}

const ParamGroup<GrainBlock, GrainContext>& grainParameters() {
    static const auto g = declare<GrainBlock, GrainContext>("grains[]", [](ParamGroup<GrainBlock, GrainContext>& g) {
        using S = GrainBlock;
        using B = dem::PackedBlock;
        using Z = dem::SizeDistribution;
        const Key material =
            g.text("material", &S::materialName, {.required = true, .doc = "Name of a [[grain_material]]."});
        const Key lo = g.vector3("min", in(&S::block, &B::lo),
                                 {.unit = "m", .required = true,
                                  .doc = "Lower corner [x, y, z] of the box the grains fill (wholly inside)."});
        const Key hi =
            g.vector3("max", in(&S::block, &B::hi), {.unit = "m", .required = true, .doc = "Upper corner of the box."});
        g.choice("packing", in(&S::block, &B::packing),
                 Names<dem::Packing>{{"lattice", dem::Packing::Lattice}, {"random", dem::Packing::Random}},
                 {.doc = "lattice: simple cubic lattice with the spacing that gives the porosity (needs porosity >= 1 "
                         "- pi/6 for equal spheres); random: non-overlapping spheres placed at random until the "
                         "porosity is reached (jams near 0.62)."});
        g.number("porosity", in(&S::block, &B::porosity),
                 {.min = 0, .max = 1, .minExclusive = true, .maxExclusive = true,
                  .doc = "Void fraction of the box, (0, 1)."});
        const Key radius = g.number("radius", &S::radius,
                                    {.unit = "m", .defaultText = "(one of radius, radius_min/max, radii)", .min = 0,
                                     .max = inf, .minExclusive = true, .doc = "One radius for all grains."});
        const Key radiusMin = g.number("radius_min", in(&S::block, &B::sizes, &Z::radiusMin),
                                       {.unit = "m", .defaultText = "(with radius_max)", .min = 0, .max = inf,
                                        .minExclusive = true, .doc = "Radii uniform in [radius_min, radius_max]."});
        const Key radiusMax = g.number("radius_max", in(&S::block, &B::sizes, &Z::radiusMax),
                                       {.unit = "m", .defaultText = "(with radius_min)", .min = 0, .max = inf,
                                        .minExclusive = true, .doc = "Upper end of the uniform radius range."});
        const Key radii = g.numbers(
            "radii", in(&S::block, &B::sizes, &Z::radii),
            {.unit = "m", .defaultText = "(with fractions)", .min = 0, .minExclusive = true,
             .doc = "Size classes (a grading curve): radii with the volume (mass) fraction of each in `fractions`."});
        const Key fractions = g.numbers("fractions", in(&S::block, &B::sizes, &Z::fractions),
                                        {.defaultText = "(with radii)", .min = 0,
                                         .doc = "Volume fraction of each class of `radii`, each >= 0, summing to 1."});
        g.vector3("velocity", in(&S::block, &B::velocity), {.unit = "m/s", .doc = "Initial velocity."});
        g.integer("seed", in(&S::block, &B::seed),
                  {.min = 0, .max = 9.0e18, .doc = "Random seed of the radii and (random packing) positions."});

        g.rule([=](const Check& c, S& g, const GrainContext& ctx) {
            g.key = c.element();
            if (ctx.dim != 3)
                c.fail(geometryParameters().key(&solver::SolverConfig::dim), std::to_string(ctx.dim),
                       fmt::format("{} needs a 3D run: grains are spheres, and their volume cannot enter a plane-flow "
                                   "porosity",
                                   g.key));
            auto it = std::find_if(ctx.materials.begin(), ctx.materials.end(),
                                   [&](const auto& m) { return m.name == g.materialName; });
            if (it == ctx.materials.end()) {
                std::string have;
                for (const auto& m : ctx.materials) have += (have.empty() ? "" : ", ") + m.name;
                c.fail(material, fmt::format("unknown grain material (defined: {})",
                                             have.empty() ? "none: add a [[grain_material]]" : have));
            }
            dem::PackedBlock& b = g.block;
            b.material = int(it - ctx.materials.begin());
            b.density = it->density;
            for (int a = 0; a < 3; ++a)
                if (!(b.hi[a] > b.lo[a])) c.fail(hi, fmt::format("must exceed {} in {}", c.name(lo), "xyz"[a]));
            const int ways = int(c.has(radius)) + int(c.has(radiusMin) || c.has(radiusMax)) +
                             int(c.has(radii) || c.has(fractions));
            if (ways != 1)
                throw InputError(fmt::format("{}: give exactly one size distribution: radius, or radius_min and "
                                             "radius_max, or radii with fractions (got {})",
                                             c.where(), ways));
            auto& sizes = b.sizes;
            if (g.radius) {
                sizes.radii = {*g.radius};
            } else if (c.has(radii)) {
                if (sizes.radii.size() == 1 && sizes.fractions.empty()) sizes.fractions = {1.0};
                if (sizes.radii.size() > 1 && sizes.fractions.size() != sizes.radii.size())
                    c.fail(fractions, fmt::format("one volume fraction per radius of {} ({} radii)", c.name(radii),
                                                  sizes.radii.size()));
                double sum = 0.0;
                for (double f : sizes.fractions) sum += f;
                if (sizes.radii.size() > 1 && std::abs(sum - 1.0) > 1e-6)
                    c.fail(fractions, fmt::format("must sum to 1 (they sum to {})", sum));
            } else {
                if (!c.has(radiusMin) || !c.has(radiusMax))
                    throw InputError(fmt::format("{}: radius_min and radius_max go together", c.where()));
                if (!(sizes.radiusMax >= sizes.radiusMin))
                    c.fail(radiusMax, fmt::format("must be at least {} ({})", c.name(radiusMin), sizes.radiusMin));
            }
        });
    });
    return g;
}

const ParamGroup<solver::CouplingParams>& couplingParameters() {
    static const auto g = declare<solver::CouplingParams>("coupling", [](ParamGroup<solver::CouplingParams>& g) {
        using S = solver::CouplingParams;
        using F = solver::coupling::GrainFluidParams;
        using P = solver::coupling::SamplingParams;
        using PG = solver::coupling::PressureGradient;
        Names<solver::CouplingModel> models = {{"drag_buoyancy", solver::CouplingModel::DragBuoyancy},
                                               {"locally_averaged", solver::CouplingModel::LocallyAveraged}};
        g.choice("model", &S::model, models,
                 {.doc = "How the fluid sees the grains. drag_buoyancy: the fluid equations as without grains, the "
                         "grains get drag and buoyancy and the fluid their reaction (the slurry also fills the "
                         "grains' volume; docs/physics.md 4). locally_averaged: the fluid carries its volume fraction "
                         "eps from the grains around it, its density is the apparent eps rho_f, the EOS reads the "
                         "intrinsic density, a grain also gets V div s, and fluid seeded among grains fills only "
                         "their pores (Robinson, Ramaioli & Luding 2014; docs/physics.md 4b; valid for h_c >= ~2 d "
                         "and 0.5 <= eps <= 1; needs simulate.delta_sph = 0)."});
        Names<solver::coupling::DragCorrelation> laws = {{"ergun_wen_yu", solver::coupling::DragCorrelation::ErgunWenYu},
                                                         {"di_felice", solver::coupling::DragCorrelation::DiFelice}};
        g.choice("drag_law", in(&S::forces, &F::correlation), laws,
                 {.doc = "Drag correlation: ergun_wen_yu (Ergun below porosity 0.8, Wen-Yu with Brown-Lawler C_d above; "
                         "docs/physics.md 4) or di_felice (Di Felice 1994, one correlation of fluidisation and "
                         "sedimentation data over the whole range: a suspension below porosity 0.8 settles about 30 % "
                         "slower under Ergun than Richardson-Zaki's law, V11)."});
        g.boolean("drag", in(&S::forces, &F::drag),
                  {.doc = "Fluid drag on the grains (coupling.drag_law)."});
        g.boolean("buoyancy", in(&S::forces, &F::buoyancy), {.doc = "Buoyancy -V grad p on the grains."});
        g.boolean("reaction", in(&S::forces, &F::reaction),
                  {.doc = "The equal and opposite reaction of drag and buoyancy on the fluid (false: one-way "
                          "coupling)."});
        g.number("sphericity", in(&S::forces, &F::sphericity),
                 {.min = 0, .max = 1, .minExclusive = true,
                  .doc = "Grain sphericity phi, (0, 1]: drag uses the effective diameter phi d."});
        const Key smoothing = g.number(
            "smoothing_length", &S::smoothing_length,
            {.unit = "m", .defaultText = "1.5 x the largest grain diameter", .min = 0, .max = inf, .minExclusive = true,
             .doc = "Coupling smoothing length h_c (fluid sampled within 2 h_c of a grain). The porosity counts the "
                    "grain itself, so a lone grain sees 1 - d^3 / (6 h_c^3): keep h_c >= 1.5 d."});
        g.number("porosity_min", in(&S::sampling, &P::porosity_min),
                 {.min = 0, .max = 1, .minExclusive = true, .maxExclusive = true,
                  .doc = "Lower clip of the porosity at a grain and, with the locally averaged model, of the "
                          "fluid fraction at a fluid particle, (0, 1)."});
        Names<PG> gradients;  // the names pressureGradientNamed knows
        for (const char* n : {"linear_fit", "shepard_difference", "gated_fit"})
            gradients.emplace_back(n, *solver::coupling::pressureGradientNamed(n));
        g.choice("pressure_gradient", in(&S::sampling, &P::pressure_gradient), gradients,
                 {.doc = "Pressure gradient at a grain: kernel-weighted linear fit (exact for hydrostatics next to a "
                         "wall), docs/physics.md 4's Shepard difference form (misses buoyancy where the kernel is cut: -30 % "
                         "on a tank bottom, -67 % on the bed of a layer 3 L0 deep), or the gated fit: the fit where the "
                         "fluid spans the grain's kernel (position covariance's least eigenvalue >= 0.25 x its largest, "
                         "Shepard sum >= 0.5), the Shepard difference elsewhere (thin sheets and fronts of a few "
                         "particles, where the fit is unstable)."});
        g.integer("refresh_steps", &S::refresh_steps,
                  {.min = 1, .max = 64,
                   .doc = "The coupling (sampling, drag, buoyancy, reaction) is evaluated afresh at most every this "
                          "many steps, and sooner when a particle or grain has moved coupling.refresh_distance, when "
                          "the held drag would outlast 0.2 x the grains' drag relaxation time, when a particle or "
                          "grain leaves, after each checkpoint; in between the grains keep their forces and the fluid "
                          "its reaction (docs/physics.md 4). 1 (the default): every step; 2 already moves V5's fronts by 8 %."});
        g.number("refresh_distance", &S::refresh_distance,
                 {.min = 0, .max = 1,
                  .doc = "With coupling.refresh_steps > 1: the coupling is evaluated afresh once a fluid particle or a "
                         "grain has moved this fraction of the coupling smoothing length since the last evaluation."});
        g.rule([=](const Check& c, S& s) {
            if (!std::isfinite(s.smoothing_length)) c.fail(smoothing, "must be finite");
        });
    });
    return g;
}

std::vector<std::string> GrainCase::materialNames() const {
    std::vector<std::string> names;
    for (const auto& m : materials) names.push_back(m.name);
    return names;
}

GrainCase readGrainCase(const CaseFile& cf, const solver::SolverConfig& config) {
    GrainCase gc;
    const std::vector<GrainMaterialSpec> specs = grainMaterialParameters().readAll(cf);
    for (const auto& m : specs) gc.materials.push_back(m.material);
    if (!specs.empty()) gc.dem = specs.front().contact;
    gc.dem.gravity = config.gravity;
    gc.dem.wall.penalty_alpha = config.contact.penalty_alpha;
    gc.dem.wall.sofscl = config.contact.sofscl;
    if (gc.dem.wall.stiffness == 0.0 && gc.dem.wall.penalty_alpha == 0.0 && gc.dem.wall.sofscl == 0.0) {
        using C = solver::SolverConfig;
        using P = solver::ContactParams;
        const auto& numerics = numericsParameters();
        throw InputError(fmt::format("{}: {} and {} are both 0: the grain-wall contact would have no stiffness; set "
                                     "one of them, or {}",
                                     cf.file().string(), numerics.key(in(&C::contact, &P::penalty_alpha)).name(),
                                     numerics.key(in(&C::contact, &P::sofscl)).name(),
                                     grainMaterialParameters()
                                         .key(in(&GrainMaterialSpec::contact, &dem::DemParams::wall,
                                                 &dem::DemWallParams::stiffness))
                                         .name()));
    }

    const std::vector<GrainBlock> blocks = grainParameters().readAll(cf, GrainContext{gc.materials, config.dim});
    gc.blocks = blocks;
    if (!gc.blocks.empty() && gc.materials.empty())
        throw InputError(cf.file().string() + ": [[grains]] without a [[grain_material]]");
    gc.coupling = couplingParameters().from(cf);
    if (gc.coupling.model == solver::CouplingModel::LocallyAveraged && config.delta_sph > 0.0)
        throw InputError(fmt::format("{}: coupling.model = \"locally_averaged\" with simulate.delta_sph = {}: density "
                                     "diffusion would smooth the apparent density eps rho_f across a bed's edge; set "
                                     "simulate.delta_sph = 0 or coupling.model = \"drag_buoyancy\"",
                                     cf.file().string(), config.delta_sph));

    for (std::size_t i = 0; i < specs.size(); ++i) gc.fingerprint += grainMaterialParameters().fingerprint(specs[i], i);
    for (std::size_t i = 0; i < blocks.size(); ++i) gc.fingerprint += grainParameters().fingerprint(blocks[i], i);
    gc.fingerprint += couplingParameters().fingerprint(gc.coupling);
    return gc;
}

}  // namespace sabo
