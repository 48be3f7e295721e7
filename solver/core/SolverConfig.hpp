#pragma once
// Run-wide numerical parameters of the SPH solver. SI units; every field documents its
// default and valid range, and validate() asserts them (the case file's [simulate] keys
// fill this struct: pipeline/SimulateParameters.cpp declares them).
#include <limits>
#include <string>
#include <vector>

#include "solver/core/BasalLawParams.hpp"
#include "solver/core/Kernel.hpp"
#include "solver/core/Vec3.hpp"

namespace sabo::solver {

// Particle-to-rigid-surface penalty contact (docs/physics.md section 5).
struct ContactParams {
    double penalty_alpha = 0.1;  // segment penalty scale alpha (LS-DYNA SLSFAC), [0, 10]
    double sofscl = 0.1;         // soft-constraint scale: K >= SOFSCL m / dt^2, [0, 1]
    double damping_ratio = 0.2;  // eta_c as a fraction of critical damping 2 sqrt(m K), [0, 1]
    // The fluid's basal resistance law (docs/physics.md 5b): `basal` on every wall part, or
    // basal_by_part[k] on global part k (WallSet numbering) when given for every part.
    BasalLaw basal;
    std::vector<BasalLaw> basal_by_part;
    const BasalLaw& basalLaw(std::size_t part) const { return basal_by_part.empty() ? basal : basal_by_part[part]; }
};

struct SolverConfig {
    // 2: plane flow in x-z (y is out of plane and stays 0, 2D kernel normalisation);
    // 3: full 3D. Particle masses in 2D are per metre of depth (kg/m).
    int dim = 3;
    double particle_spacing = 0.0;  // L0, m, > 0 (no default: case-specific)
    // Smoothing length ratio, (1, 2]. Cases keep docs/physics.md's (1, 1.5] (the case file checks
    // it; paper debris case 1.05); up to 2 admits the reference code's h = sqrt(3) dp.
    double h_over_L0 = 1.25;
    KernelType kernel = KernelType::CubicSpline;
    Vec3 gravity{0.0, 0.0, -9.81};  // m/s^2

    double cfl = 0.25;              // C_cfl in dt = C h / (c_max + |v|_max), (0, 0.5]
    double dt_max = std::numeric_limits<double>::infinity();  // s, > 0
    double av_alpha = 0.05;         // Monaghan artificial viscosity alpha, [0, 1]
    double av_beta = 0.0;           // Monaghan beta, [0, 2] (0 for free-surface flow)
    double delta_sph = 0.0;         // density diffusion delta (Molteni & Colagrossi), [0, 0.5]; 0 = off
    // Pair terms and EOS see each density as at least its material's cut-off density (rho0
    // for p_cut = 0); rho itself is unchanged: solver/sph/DensityFloor.hpp. false = plain scheme
    // (the default: the validation cases V1-V6 are measured with it; the Yohutagawa case sets true).
    bool density_floor = false;
    ContactParams contact;

    int reorder_interval = 25;      // steps between cell-order sorts of the particle arrays, >= 1

    double smoothingLength() const { return h_over_L0 * particle_spacing; }
    // Throws sabo::InputError "<where>: expected <condition> (got <value>)" (Validate.hpp).
    void validate(const std::string& where = "solver") const;
};

}  // namespace sabo::solver
