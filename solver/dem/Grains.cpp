#include "solver/dem/Grains.hpp"

#include <algorithm>
#include <numbers>

namespace sabo::solver::dem {

void Grains::reserve(std::size_t n) {
    for (auto* fld : {&x, &v, &w, &f, &torque, &fExt}) fld->reserve(n);
    for (auto* fld : {&radius, &m, &inertia}) fld->reserve(n);
    for (auto* fld : {&material, &contacts, &wallContacts}) fld->reserve(n);
    id.reserve(n);
}

void Grains::add(const Vec3& pos, const Vec3& vel, double r, double rho, int materialIndex) {
    const double mass = rho * sphereVolume(r);
    id.push_back(static_cast<std::int64_t>(x.size()));
    x.push_back(pos);
    v.push_back(vel);
    w.push_back(Vec3::Zero());
    f.push_back(Vec3::Zero());
    torque.push_back(Vec3::Zero());
    fExt.push_back(Vec3::Zero());
    radius.push_back(r);
    m.push_back(mass);
    inertia.push_back(0.4 * mass * r * r);
    material.push_back(materialIndex);
    contacts.push_back(0);
    wallContacts.push_back(0);
}

namespace {
template <class T>
void keepOnly(std::vector<T>& field, const std::vector<std::uint32_t>& keep) {
    for (std::size_t k = 0; k < keep.size(); ++k) field[k] = field[keep[k]];  // keep[k] >= k: in place
    field.resize(keep.size());
}
}  // namespace

void Grains::select(const std::vector<std::uint32_t>& keep) {
    for (auto* fld : {&x, &v, &w, &f, &torque, &fExt}) keepOnly(*fld, keep);
    for (auto* fld : {&radius, &m, &inertia}) keepOnly(*fld, keep);
    for (auto* fld : {&material, &contacts, &wallContacts}) keepOnly(*fld, keep);
    keepOnly(id, keep);
}

double Grains::maxRadius() const {
    return radius.empty() ? 0.0 : *std::max_element(radius.begin(), radius.end());
}

}  // namespace sabo::solver::dem
