#pragma once
// Penalty contact of a particle (slave) on a rigid FEM surface (master), docs/physics.md
// section 5 (LS-DYNA *CONTACT_AUTOMATIC_NODES_TO_SURFACE with SOFT = 1):
//   gap g = d - r_c;  when g < 0:  F_n = (-K g - eta v_n) n  (never adhesive),
//   K = max(alpha K_b A / l_max, SOFSCL m / dt^2),  eta = 2 zeta sqrt(m K),
//   the normal force only: Coulomb friction acts on the wall's whole normal push, mirror
//   images included (WallFriction.hpp).
// K_b is the particle material's bulk modulus (our choice: a rigid shell has no modulus
// of its own); l_max the triangle's longest edge (LS-DYNA uses the shell's diagonal).
#include "solver/core/SolverConfig.hpp"
#include "solver/walls/RigidSurface.hpp"

namespace sabo::solver::surface_contact {

struct Slave {
    Vec3 x, v;
    double m;             // kg (2D: kg per metre of depth)
    double radius;        // contact radius r_c, m (L0/2 for SPH)
    double bulkModulus;   // K_b, Pa
};

// Penalty stiffness against triangle t of surface s, N/m.
double stiffness(const RigidSurface& s, int t, const Slave& p, double dt, const ContactParams& c);

// Normal force on the particle from one hit (zero if the gap is open).
Vec3 force(const RigidSurface& s, const SurfaceHit& hit, const Slave& p, double dt, const ContactParams& c);

}  // namespace sabo::solver::surface_contact
