#include "solver/core/SolverConfig.hpp"

#include "solver/core/Validate.hpp"

namespace sabo::solver {

void SolverConfig::validate(const std::string& where) const {
    SABO_EXPECT(where, dim == 2 || dim == 3, dim);
    SABO_EXPECT(where, particle_spacing > 0.0, particle_spacing);
    SABO_EXPECT(where, h_over_L0 > 1.0 && h_over_L0 <= 2.0, h_over_L0);
    SABO_EXPECT(where, cfl > 0.0 && cfl <= 0.5, cfl);
    SABO_EXPECT(where, dt_max > 0.0, dt_max);
    SABO_EXPECT(where, av_alpha >= 0.0 && av_alpha <= 1.0, av_alpha);
    SABO_EXPECT(where, av_beta >= 0.0 && av_beta <= 2.0, av_beta);
    SABO_EXPECT(where, delta_sph >= 0.0 && delta_sph <= 0.5, delta_sph);
    SABO_EXPECT(where, contact.penalty_alpha >= 0.0 && contact.penalty_alpha <= 10.0, contact.penalty_alpha);
    SABO_EXPECT(where, contact.sofscl >= 0.0 && contact.sofscl <= 1.0, contact.sofscl);
    SABO_EXPECT(where, contact.damping_ratio >= 0.0 && contact.damping_ratio <= 1.0, contact.damping_ratio);
    SABO_EXPECT(where, reorder_interval >= 1, reorder_interval);
    contact.basal.validate(where + ": contact.basal");
    for (std::size_t k = 0; k < contact.basal_by_part.size(); ++k)
        contact.basal_by_part[k].validate(where + ": contact.basal_by_part[" + std::to_string(k) + "]");
}

void BasalLaw::validate(const std::string& where) const {
    SABO_EXPECT(where, mu >= 0.0 && mu <= 2.0, mu);
    // Weakening lowers mu from its value at rest.
    SABO_EXPECT(where, mu_weakened >= 0.0 && mu_weakened <= mu, mu_weakened);
    SABO_EXPECT(where, weakening_speed > 0.0, weakening_speed);
    SABO_EXPECT(where, xi > 0.0, xi);
    SABO_EXPECT(where, cohesion >= 0.0, cohesion);
    SABO_EXPECT(where, pore_pressure_ratio >= 0.0 && pore_pressure_ratio < 1.0, pore_pressure_ratio);
    SABO_EXPECT(where, pore_pressure_relaxation > 0.0, pore_pressure_relaxation);
}

}  // namespace sabo::solver
