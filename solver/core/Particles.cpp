#include "solver/core/Particles.hpp"

namespace sabo::solver {

namespace {
template <class T>
void permuteField(std::vector<T>& field, const std::vector<std::uint32_t>& order, std::vector<T>& scratch) {
    scratch.resize(order.size());
    const auto n = static_cast<std::int64_t>(order.size());
#pragma omp parallel for schedule(static) if (n >= 4096)  // as forEachParticle
    for (std::int64_t k = 0; k < n; ++k) scratch[k] = field[order[k]];
    field.swap(scratch);
}
}  // namespace

void Particles::reserve(std::size_t n) {
    for (auto* f : {&x, &v, &a, &fc}) f->reserve(n);
    for (auto* f : {&rho, &drho, &p, &epsp, &m, &muEff, &eps}) f->reserve(n);
    s.reserve(n);
    material.reserve(n);
    id.reserve(n);
}

void Particles::add(const Vec3& pos, const Vec3& vel, double mass, double density, int materialIndex) {
    id.push_back(static_cast<std::int64_t>(x.size()));
    x.push_back(pos);
    v.push_back(vel);
    a.push_back(Vec3::Zero());
    fc.push_back(Vec3::Zero());
    rho.push_back(density);
    drho.push_back(0.0);
    p.push_back(0.0);
    epsp.push_back(0.0);
    m.push_back(mass);
    muEff.push_back(0.0);
    eps.push_back(1.0);
    s.push_back(Sym3{});
    material.push_back(materialIndex);
}

void Particles::permute(const std::vector<std::uint32_t>& order) {
    for (auto* f : {&x, &v, &a, &fc}) permuteField(*f, order, scratchVec_);
    for (auto* f : {&rho, &drho, &p, &epsp, &m, &muEff, &eps}) permuteField(*f, order, scratchReal_);
    permuteField(s, order, scratchSym_);
    permuteField(id, order, scratchInt_);
    // material is int32: route through the int64 scratch to avoid a fifth buffer type.
    scratchInt_.resize(order.size());
    for (std::size_t k = 0; k < order.size(); ++k) scratchInt_[k] = material[order[k]];
    material.resize(order.size());
    for (std::size_t k = 0; k < order.size(); ++k) material[k] = static_cast<std::int32_t>(scratchInt_[k]);
}

}  // namespace sabo::solver
