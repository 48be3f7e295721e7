#pragma once
// DEM spheres as structure-of-arrays (docs/physics.md section 3). Fields, units:
//   x position m, v velocity m/s, w angular velocity rad/s, f contact force N and
//   torque contact torque N m of the last force evaluation, fExt external force N held
//   constant over a DemStepper::advance (drag and buoyancy from the fluid; gravity is
//   added by the stepper), radius m, m mass kg, inertia kg m^2 (solid sphere 2/5 m R^2),
//   material index into the grain materials, id stable grain id (contact history keys),
//   contacts grain-grain and wallContacts grain-surface contact counts (output fields).
#include <cstdint>
#include <numbers>
#include <vector>

#include "solver/core/Vec3.hpp"

namespace sabo::solver::dem {

// Volume of a sphere of radius r, m^3.
inline double sphereVolume(double r) { return 4.0 / 3.0 * std::numbers::pi * r * r * r; }

struct Grains {
    std::vector<Vec3> x, v, w, f, torque, fExt;
    std::vector<double> radius, m, inertia;
    std::vector<std::int32_t> material, contacts, wallContacts;
    std::vector<std::int64_t> id;

    std::size_t size() const { return x.size(); }
    void reserve(std::size_t n);
    // Appends a solid sphere of radius r and density rho at rest; id = running index.
    void add(const Vec3& pos, const Vec3& vel, double r, double rho, int materialIndex);
    double maxRadius() const;
    // Keeps grains keep[0] < keep[1] < ... (ascending old indices, now 0, 1, ...), drops the
    // rest (the outflow, DemStepper::removeOutside). In place, no allocation.
    void select(const std::vector<std::uint32_t>& keep);
};

}  // namespace sabo::solver::dem
