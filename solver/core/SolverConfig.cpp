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
    SABO_EXPECT(where, contact.friction >= 0.0 && contact.friction <= 2.0, contact.friction);
    // Weakening lowers mu from its value at rest.
    SABO_EXPECT(where, contact.friction_weakened >= 0.0 && contact.friction_weakened <= contact.friction,
                contact.friction_weakened);
    SABO_EXPECT(where, contact.friction_weakening_speed > 0.0, contact.friction_weakening_speed);
    SABO_EXPECT(where, contact.damping_ratio >= 0.0 && contact.damping_ratio <= 1.0, contact.damping_ratio);
    SABO_EXPECT(where, reorder_interval >= 1, reorder_interval);
}

}  // namespace sabo::solver
