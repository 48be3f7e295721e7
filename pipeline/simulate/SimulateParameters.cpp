// The case-file parameters of `pipeline simulate`: name, unit, default, valid range and
// meaning (README's case-file reference is generated from them). Defaults of the
// numerical parameters are the solver's own (solver/core/SolverConfig.hpp, Material.hpp).
#include "pipeline/simulate/Simulate.hpp"
#include "pipeline/simulate/SimulateGrains.hpp"
#include "pipeline/simulate/TerrainSimulate.hpp"

#include "solver/core/Material.hpp"
#include "solver/core/SolverConfig.hpp"

#include <limits>

namespace sabo {

std::vector<ParamSpec> simulateParameters() {
    using T = ParamType;
    const double inf = std::numeric_limits<double>::infinity();
    const solver::SolverConfig c;
    const solver::MaterialParams m;
    const char* forSimulate = "(required by simulate)";
    std::vector<ParamSpec> all = {
        // [simulate]: run control and numerics.
        {.key = "simulate.dimension", .type = T::Integer, .defaultValue = 3LL, .min = 2, .max = 3,
         .doc = "2: plane flow in the x-z plane (y is out of plane, masses and forces per metre of depth); "
                "3: full 3D."},
        {.key = "simulate.particle_spacing", .type = T::Number, .unit = "m", .defaultText = "(required by simulate; terrain cases: seeding.particle_spacing)", .min = 0,
         .max = inf, .minExclusive = true, .doc = "Initial particle spacing L0 of the fluid blocks."},
        {.key = "simulate.h_over_L0", .type = T::Number, .defaultValue = c.h_over_L0, .min = 1, .max = 1.5,
         .minExclusive = true, .doc = "Smoothing length h as a multiple of L0 (h must lie in (L0, 1.5 L0])."},
        {.key = "simulate.kernel", .type = T::Choice, .defaultValue = std::string("cubic_spline"),
         .choices = {"cubic_spline", "wendland_c2"}, .doc = "SPH kernel (support 2h)."},
        {.key = "simulate.gravity", .type = T::NumberList, .unit = "m/s2",
         .defaultValue = std::vector<double>{c.gravity.x(), c.gravity.y(), c.gravity.z()}, .listSize = 3,
         .doc = "Gravity vector; 2D runs need its y component 0."},
        {.key = "simulate.end_time", .type = T::Number, .unit = "s", .defaultText = forSimulate, .min = 0,
         .max = inf, .minExclusive = true, .doc = "Simulated time at which the run ends."},
        {.key = "simulate.output_interval", .type = T::Number, .unit = "s", .defaultText = "end_time / 50",
         .min = 0, .max = inf, .minExclusive = true,
         .doc = "Simulated time between particle snapshots (the first is written at t = 0)."},
        {.key = "simulate.probe_interval", .type = T::Number, .unit = "s", .defaultText = "output_interval / 10",
         .min = 0, .max = inf, .minExclusive = true, .doc = "Simulated time between rows of probes.csv."},
        {.key = "simulate.checkpoint_interval", .type = T::Number, .unit = "s", .defaultText = "output_interval",
         .min = 0, .max = inf, .minExclusive = true,
         .doc = "Simulated time between checkpoints (one file, overwritten; also written on Ctrl-C)."},
        {.key = "simulate.stop_at_rest", .type = T::Boolean, .defaultValue = false,
         .doc = "End the run before end_time once the flow has come to rest: less "
                "than rest_mass_fraction of its mass (slurry and grains) is faster than rest_speed at every probe row "
                "for rest_duration. The Yohutagawa study ran until the flow came to rest (CASE-YOHUTAGAWA.md)."},
        {.key = "simulate.rest_speed", .type = T::Number, .unit = "m/s", .defaultValue = 0.1, .min = 0, .max = inf,
         .minExclusive = true, .doc = "Material slower than this is at rest (stop_at_rest; analyse.rest_speed has the same default)."},
        {.key = "simulate.rest_mass_fraction", .type = T::Number, .defaultValue = 0.01, .min = 0, .max = 0.5,
         .minExclusive = true,
         .doc = "Fraction of the mass allowed to move faster than rest_speed when the flow counts as at rest (stop_at_rest)."},
        {.key = "simulate.rest_duration", .type = T::Number, .unit = "s", .defaultValue = 10.0, .min = 0, .max = inf,
         .doc = "Simulated time the flow must stay at rest before the run ends (stop_at_rest; checked at every probe row)."},
        {.key = "simulate.outflow_part", .type = T::String,
         .defaultText = "terrain cases: \"terrain\"; otherwise none",
         .doc = "Outflow boundary: a wall part (a name as in probes.csv: a mesh part such as terrain, a box, an open "
                "tank's NAME.floor) whose plan footprint, the union of its triangles seen from above, is the model's "
                "extent. SPH particles and grains whose plan position (x, y) leaves it are removed from the run and "
                "counted as outflow (probes.csv outflow_* columns, summary.json outflow); a terrain mesh covers the "
                "DEM's valid area, so on a terrain this is material that left the mapped area. \"\" = none."},
        {.key = "simulate.outflow_box", .type = T::NumberList, .unit = "m", .defaultText = "none", .listSize = 6,
         .doc = "Outflow boundary: [xmin, ymin, zmin, xmax, ymax, zmax]; material outside this box is removed as "
                "outflow (2D: y not tested). Combines with outflow_part and outflow_depth (any of them removes)."},
        {.key = "simulate.outflow_depth", .type = T::Number, .unit = "m", .defaultText = "terrain cases: 10; otherwise none",
         .min = 0, .max = inf, .minExclusive = true,
         .doc = "Outflow safety net: material lower (z) than the lowest wall node minus this is removed as outflow "
                "(it has left the model downwards, e.g. through the bed); inf = none."},
        {.key = "simulate.threads", .type = T::Integer, .defaultValue = 0LL, .min = 0, .max = 1024,
         .doc = "OpenMP threads, 0 = all cores; `--threads` overrides it."},
        {.key = "simulate.velocity_scale", .type = T::Number, .unit = "m/s",
         .defaultText = "sqrt(2 g H + v0^2): g the magnitude of gravity, H from the lowest wall or fluid point to the highest fluid point, v0 the largest initial speed",
         .min = 0, .max = inf, .minExclusive = true,
         .doc = "Largest flow speed expected; every material's c0 must be at least 10 times it (weak "
                "compressibility, density errors near 1%)."},
        {.key = "simulate.cfl", .type = T::Number, .defaultValue = c.cfl, .min = 0, .max = 0.5, .minExclusive = true,
         .doc = "Courant number C in dt = C h / (c_max + v_max) (PHYSICS.md 7)."},
        {.key = "simulate.dt_max", .type = T::Number, .unit = "s", .defaultText = "none", .min = 0, .max = inf,
         .minExclusive = true, .doc = "Upper bound on the time step."},
        {.key = "simulate.av_alpha", .type = T::Number, .defaultValue = c.av_alpha, .min = 0, .max = 1,
         .doc = "Monaghan artificial viscosity alpha."},
        {.key = "simulate.av_beta", .type = T::Number, .defaultValue = c.av_beta, .min = 0, .max = 2,
         .doc = "Monaghan artificial viscosity beta (0 for free-surface flow)."},
        {.key = "simulate.delta_sph", .type = T::Number, .defaultValue = c.delta_sph, .min = 0, .max = 0.5,
         .doc = "Density diffusion delta (Molteni & Colagrossi 2009); 0 = off."},
        {.key = "simulate.density_floor", .type = T::Boolean, .defaultValue = c.density_floor,
         .doc = "In the pair terms (volumes m/rho, stress / rho^2, artificial viscosity) and the EOS, count each "
                "particle's density as at least the density where its material's EOS reaches p_cut (rho0 for p_cut = "
                "0): a particle thinned below it by separating from the bulk (continuity keeps its gap) would push "
                "with 1/rho^2 times its stress and lose its sound speed; the continuity density itself is unchanged "
                "(solver/sph/DensityFloor.hpp). The outputs' particle volumes (snapshot field volume, flow depths, "
                "hazard maps, deposits) are m / that density too. false: the plain scheme (the validation cases are measured with it)."},
        {.key = "simulate.reorder_interval", .type = T::Integer, .defaultValue = (long long)c.reorder_interval,
         .min = 1, .max = 1e9, .doc = "Steps between cell-order sorts of the particle arrays (speed only)."},
        {.key = "simulate.contact.penalty_alpha", .type = T::Number, .defaultValue = c.contact.penalty_alpha,
         .min = 0, .max = 10, .doc = "Segment penalty scale (LS-DYNA SLSFAC) of particle-wall contact (PHYSICS.md 5)."},
        {.key = "simulate.contact.sofscl", .type = T::Number, .defaultValue = c.contact.sofscl, .min = 0, .max = 1,
         .doc = "Soft-constraint scale: contact stiffness at least SOFSCL m / dt^2."},
        {.key = "simulate.contact.friction", .type = T::Number, .defaultValue = c.contact.friction, .min = 0,
         .max = 2, .doc = "Coulomb friction coefficient between fluid particles and walls: tangential force at most mu N, N the wall's whole normal push (mirror images and penalty). With friction_weakening_speed set, its value at rest."},
        {.key = "simulate.contact.friction_weakened", .type = T::Number, .defaultValue = c.contact.friction_weakened,
         .min = 0, .max = 2, .doc = "mu_w, the fluid-wall friction at high slip speed v: mu(v) = mu_w + (mu - mu_w) / (1 + v / U_w) "
                "(velocity weakening, Lucas, Mangeney & Ampuero 2014); at most simulate.contact.friction."},
        {.key = "simulate.contact.friction_weakening_speed", .type = T::Number, .unit = "m/s",
         .defaultValue = c.contact.friction_weakening_speed, .min = 0, .max = inf, .minExclusive = true,
         .doc = "U_w, the slip speed at which mu is halfway from its value at rest to mu_w; inf = constant mu (no weakening)."},
        {.key = "simulate.contact.no_slip", .type = T::Boolean, .defaultValue = c.contact.no_slip,
         .doc = "No-slip walls for the fluid: mirror images carry 2 v_wall - v in the viscous terms (Adami et al. "
                "2012); false: free slip."},
        {.key = "simulate.contact.damping_ratio", .type = T::Number, .defaultValue = c.contact.damping_ratio,
         .min = 0, .max = 1, .doc = "Contact damping as a fraction of critical."},

        // [[material]]: one table per material.
        {.key = "material[].name", .type = T::String, .required = true,
         .doc = "Name the [[fluid]] blocks refer to (unique)."},
        {.key = "material[].model", .type = T::Choice, .defaultValue = std::string("newtonian"),
         .choices = {"newtonian", "bingham", "meph"},
         .doc = "Newtonian fluid (viscosity mu), Bingham-Papanastasiou fluid (mu, tau_y, papanastasiou_m, "
                "mu_max) or MEPH elastic-plastic-hydro slurry (shear_modulus, yield_stress, hardening_modulus) "
                "(PHYSICS.md 2.1, 2.2)."},
        {.key = "material[].rho0", .type = T::Number, .unit = "kg/m3", .defaultValue = m.rho0, .min = 0, .max = inf,
         .minExclusive = true, .doc = "Reference density of the Murnaghan EOS."},
        {.key = "material[].c0", .type = T::Number, .unit = "m/s", .defaultText = "10 x simulate.velocity_scale",
         .min = 0, .max = inf, .minExclusive = true, .doc = "Numerical sound speed of the Murnaghan EOS."},
        {.key = "material[].gamma", .type = T::Number, .defaultValue = m.gamma, .min = 1, .max = 15,
         .doc = "Murnaghan exponent."},
        {.key = "material[].p_cut", .type = T::Number, .unit = "Pa", .defaultValue = m.p_cut, .min = -inf, .max = 0,
         .doc = "Pressure cut-off (least pressure); 0 = no tension."},
        {.key = "material[].mu", .type = T::Number, .unit = "Pa s", .defaultValue = m.mu, .min = 0, .max = inf,
         .doc = "Dynamic viscosity (newtonian, bingham)."},
        {.key = "material[].tau_y", .type = T::Number, .unit = "Pa", .defaultValue = m.tau_y, .min = 0, .max = inf,
         .doc = "Bingham yield stress (bingham only)."},
        {.key = "material[].papanastasiou_m", .type = T::Number, .unit = "s", .defaultValue = m.papanastasiou_m,
         .min = 0, .max = inf, .minExclusive = true, .doc = "Papanastasiou regularisation exponent (bingham)."},
        {.key = "material[].mu_max", .type = T::Number, .unit = "Pa s", .defaultValue = m.mu_max, .min = 0,
         .max = inf, .minExclusive = true, .doc = "Cap on the effective viscosity (bingham), >= mu."},
        {.key = "material[].shear_modulus", .type = T::Number, .unit = "Pa", .defaultValue = m.shear_modulus,
         .min = 0, .max = inf, .doc = "Shear modulus G (meph; must be > 0 there)."},
        {.key = "material[].yield_stress", .type = T::Number, .unit = "Pa", .defaultValue = m.yield_stress,
         .min = 0, .max = inf, .doc = "Initial yield stress sigma_y0 (meph)."},
        {.key = "material[].hardening_modulus", .type = T::Number, .unit = "Pa", .defaultValue = m.hardening_modulus,
         .min = 0, .max = inf, .doc = "Plastic hardening modulus E_h (meph)."},

        // [[fluid]]: boxes filled with particles.
        {.key = "fluid[].material", .type = T::String, .required = true, .doc = "Name of a [[material]]."},
        {.key = "fluid[].min", .type = T::NumberList, .unit = "m", .listSize = 3, .required = true,
         .doc = "Lower corner [x, y, z] of the box filled at spacing L0 (2D: y ignored)."},
        {.key = "fluid[].max", .type = T::NumberList, .unit = "m", .listSize = 3, .required = true,
         .doc = "Upper corner [x, y, z] of the box."},
        {.key = "fluid[].velocity", .type = T::NumberList, .unit = "m/s",
         .defaultValue = std::vector<double>{0.0, 0.0, 0.0}, .listSize = 3, .doc = "Initial velocity."},
        {.key = "fluid[].hydrostatic", .type = T::Boolean, .defaultValue = true,
         .doc = "Start in hydrostatic balance below the box's top (its free surface) instead of at rho0."},

        // [[rigid]]: walls and obstacles.
        {.key = "rigid[].name", .type = T::String, .required = true,
         .doc = "Part name in probes.csv (open tanks: `NAME.floor`, `NAME.x-`, `NAME.x+`, `NAME.y-`, `NAME.y+`)."},
        {.key = "rigid[].type", .type = T::Choice, .choices = {"open_tank", "box", "cylinder", "drum", "mesh"},
         .required = true,
         .doc = "open_tank: box walls open at the top, fluid inside; box: closed block, fluid outside; "
                "cylinder: closed cylinder, fluid outside; drum: closed cylinder, fluid and grains inside (blocks are "
                "clipped to its inside, L0/2 and a grain radius clear of its wall); mesh: a physical group of a .msh "
                "file."},
        {.key = "rigid[].min", .type = T::NumberList, .unit = "m", .defaultText = "(open_tank, box: required)",
         .listSize = 3, .doc = "Lower corner of an open_tank or box (2D: y ignored)."},
        {.key = "rigid[].max", .type = T::NumberList, .unit = "m", .defaultText = "(open_tank, box: required)",
         .listSize = 3, .doc = "Upper corner of an open_tank or box."},
        {.key = "rigid[].center", .type = T::NumberList, .unit = "m", .defaultText = "(cylinder: required)",
         .listSize = 3, .doc = "Centre of a cylinder's base (its lowest point along the axis)."},
        {.key = "rigid[].radius", .type = T::Number, .unit = "m", .defaultText = "(cylinder: required)", .min = 0,
         .max = inf, .minExclusive = true, .doc = "Cylinder radius."},
        {.key = "rigid[].height", .type = T::Number, .unit = "m", .defaultText = "(cylinder: required)", .min = 0,
         .max = inf, .minExclusive = true, .doc = "Cylinder length along its axis."},
        {.key = "rigid[].angular_velocity", .type = T::NumberList, .unit = "rad/s",
         .defaultValue = std::vector<double>{0.0, 0.0, 0.0}, .listSize = 3,
         .doc = "cylinder, drum: spin about the part's own axis (a vector along it; e.g. 102 rpm = 10.68 rad/s). The "
                "surface keeps its shape as it turns, so only the contacts see the wall velocity omega x r "
                "(VALIDATION.md V6)."},
        {.key = "rigid[].axis", .type = T::Choice, .defaultValue = std::string("z"), .choices = {"x", "y", "z"},
         .doc = "Cylinder axis (2D runs: y)."},
        {.key = "rigid[].file", .type = T::Path, .defaultText = "(mesh: required)",
         .doc = "MSH file written by build-terrain (e.g. ../runs/x/mesh/terrain.msh)."},
        {.key = "rigid[].group", .type = T::String, .defaultText = "(mesh: required)",
         .doc = "Physical group (part) of the mesh file to use."},
    };
    for (auto& p : grainParameters()) all.push_back(p);
    for (auto& p : terrainSimulateParameters()) all.push_back(p);
    return all;
}

}  // namespace sabo
