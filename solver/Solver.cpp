#include "solver/Solver.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <limits>
#include <omp.h>
#include <spdlog/spdlog.h>

#include "solver/coupling/SurfaceContact.hpp"
#include "solver/sph/ArtificialViscosity.hpp"
#include "solver/sph/BinghamViscosity.hpp"
#include "solver/sph/Continuity.hpp"
#include "solver/sph/DensityDiffusion.hpp"
#include "solver/sph/ElasticPlasticHydro.hpp"
#include "solver/sph/Gravity.hpp"
#include "solver/sph/Momentum.hpp"
#include "solver/sph/Murnaghan.hpp"
#include "solver/sph/VelocityGradient.hpp"
#include "terrain/Error.hpp"

namespace sabo::solver {

namespace {
SolverConfig validated(SolverConfig c) {
    c.validate("solver");
    if (c.dim == 2 && c.gravity.y() != 0.0)
        throw InputError(fmt::format("solver: gravity y must be 0 in a 2D (x-z) run (got {})", c.gravity.y()));
    return c;
}
}  // namespace

Solver::Solver(SolverConfig config, std::vector<MaterialParams> materials)
    : config_(validated(std::move(config))),
      materials_(std::move(materials)),
      kernel_(config_.kernel, config_.dim, config_.smoothingLength()) {
    if (materials_.empty()) throw InputError("solver: at least one material is required");
    for (const auto& m : materials_) m.validate("material '" + m.name + "'");
}

int Solver::addWalls(TriangleSurface surface, const std::string& where) {
    if (ready_) throw std::logic_error("Solver::addWalls after initialize()");
    const int offset = static_cast<int>(partNames_.size());
    for (const auto& n : surface.partNames) partNames_.push_back(n);
    walls_.emplace_back(std::move(surface), config_.particle_spacing, where);
    wallPartOffset_.push_back(offset);
    return offset;
}

void Solver::prepare() {
    const std::size_t n = particles_.size();
    for (std::size_t i = 0; i < n; ++i) {
        const int mat = particles_.material[i];
        if (mat < 0 || mat >= static_cast<int>(materials_.size()))
            throw InputError(fmt::format("particle {}: material index {} out of range (have {} materials)", i, mat,
                                         materials_.size()));
        if (!(particles_.m[i] > 0.0) || !(particles_.rho[i] > 0.0))
            throw InputError(fmt::format("particle {}: mass and density must be > 0", i));
        if (config_.dim == 2 && (particles_.x[i].y() != 0.0 || particles_.v[i].y() != 0.0))
            throw InputError(fmt::format("particle {}: a 2D run needs y = 0 and v_y = 0", i));
    }
    pOverRho2_.resize(n);
    soundSpeed_.resize(n);
    sOverRho2_.resize(n);
    pairCount_.resize(n);
    partForceByThread_.assign(std::size_t(omp_get_max_threads()) * partNames_.size(), Vec3::Zero());
    state_.partForces.resize(partNames_.size(), Vec3::Zero());
    // Contact step limit: the segment penalty must stay below leapfrog's stability bound
    // (omega dt < 2); 0.3 sqrt(m/K) leaves a margin. The soft constraint scales with dt
    // by construction and needs no limit.
    dtContact_ = std::numeric_limits<double>::infinity();
    double mMin = std::numeric_limits<double>::infinity(), kbMax = 0.0;
    for (std::size_t i = 0; i < n; ++i) mMin = std::min(mMin, particles_.m[i]);
    for (const auto& m : materials_) kbMax = std::max(kbMax, m.bulkModulus());
    for (const auto& w : walls_)
        for (int t = 0; t < static_cast<int>(w.mesh().triangles.size()); ++t) {
            const double k = config_.contact.penalty_alpha * kbMax * w.triangleArea(t) / w.triangleMaxEdge(t);
            if (k > 0.0) dtContact_ = std::min(dtContact_, 0.3 * std::sqrt(mMin / k));
        }
    ready_ = true;
}

void Solver::initialize() {
    prepare();
    state_ = SolverState{};
    state_.partForces.assign(partNames_.size(), Vec3::Zero());
    updateNeighbours();
    updatePressure();
    updateDeviatoricStress(0.0);
    computeRates();
    contactWalls(chooseTimeStep().dt);
}

void Solver::resume(const SolverState& state) {
    prepare();
    state_ = state;
    state_.partForces.resize(partNames_.size(), Vec3::Zero());
}

StepInfo Solver::step() {
    if (!ready_) throw std::logic_error("Solver::step before initialize() or resume()");
    const StepLimit limit = chooseTimeStep();
    const double dt = limit.dt;
    kick(0.5 * dt);
    drift(dt);
    ++state_.step;
    updateNeighbours();
    updatePressure();
    updateDeviatoricStress(dt);
    computeRates();
    contactWalls(dt);
    kick(0.5 * dt);
    state_.time += dt;
    spdlog::debug("step {} t = {:.6e} s dt = {:.3e} s (limited by {})", state_.step, state_.time, dt,
                  toString(limit.criterion));
    return {state_.step, state_.time, dt, limit.criterion};
}

StepLimit Solver::chooseTimeStep() const {
    const Particles& P = particles_;
    const auto n = static_cast<std::int64_t>(P.size());
    double cMax = 0.0, vMax = 0.0, aMax = 0.0, nuMax = 0.0;
#pragma omp parallel for schedule(static) reduction(max : cMax, vMax, aMax, nuMax)
    for (std::int64_t i = 0; i < n; ++i) {
        const MaterialParams& mat = materials_[P.material[i]];
        double c = murnaghan::soundSpeed(P.rho[i], mat);
        if (mat.model == MaterialModel::ElasticPlasticHydro)  // shear waves stiffen the solid
            c = std::sqrt(c * c + 4.0 / 3.0 * mat.shear_modulus / P.rho[i]);
        cMax = std::max(cMax, c);
        vMax = std::max(vMax, P.v[i].norm());
        aMax = std::max(aMax, P.a[i].norm());
        nuMax = std::max(nuMax, P.muEff[i] / P.rho[i]);
    }
    return sabo::solver::chooseTimeStep(
        {kernel_.h(), config_.cfl, cMax, vMax, aMax, nuMax, dtContact_, config_.dt_max});
}

void Solver::kick(double dt) {
    Particles& P = particles_;
    forEachParticle(P.size(), [&](std::size_t i) {
        P.v[i] += dt * P.a[i];
        P.rho[i] += dt * P.drho[i];
    });
    Vec3 f = Vec3::Zero();  // serial: a fixed summation order
    for (const Vec3& fi : P.fc) f += fi;
    state_.wallImpulse += dt * f;
}

void Solver::drift(double dt) {
    Particles& P = particles_;
    forEachParticle(P.size(), [&](std::size_t i) { P.x[i] += dt * P.v[i]; });
}

void Solver::updateNeighbours() {
    grid_.build(particles_.x, kernel_.support());
    if (state_.step % config_.reorder_interval == 0) {  // keep neighbours close in memory
        particles_.permute(grid_.order());
        grid_.build(particles_.x, kernel_.support());
    }
}

void Solver::updatePressure() {
    Particles& P = particles_;
    forEachParticle(P.size(), [&](std::size_t i) {
        const MaterialParams& mat = materials_[P.material[i]];
        P.p[i] = murnaghan::pressure(P.rho[i], mat);
        soundSpeed_[i] = murnaghan::soundSpeed(P.rho[i], mat);
        pOverRho2_[i] = P.p[i] / (P.rho[i] * P.rho[i]);
    });
}

void Solver::updateDeviatoricStress(double dt) {
    Particles& P = particles_;
    const double R = kernel_.support();
    forEachParticle(P.size(), [&](std::size_t i) {
        Mat3 L = Mat3::Zero();
        grid_.forEachNeighbor(P.x, i, R, [&](std::uint32_t j, const Vec3& xij, double r2) {
            if (j == i) return;
            const Vec3 gW = kernel_.gradW(xij, std::sqrt(r2));
            L += velocity_gradient::pair(P.m[j], P.rho[j], P.v[j] - P.v[i], gW);
        });
        const MaterialParams& mat = materials_[P.material[i]];
        const Sym3 D = velocity_gradient::strainRate(L);
        if (mat.model == MaterialModel::Null) {
            P.s[i] = bingham::stress(D, mat, &P.muEff[i]);
        } else {
            const auto next = elastic_plastic_hydro::update({P.s[i], P.epsp[i]}, D, velocity_gradient::spin(L), dt, mat);
            P.s[i] = next.s;
            P.epsp[i] = next.epsp;
            P.muEff[i] = 0.0;
        }
        sOverRho2_[i] = P.s[i] * (1.0 / (P.rho[i] * P.rho[i]));
    });
}

void Solver::computeRates() {
    Particles& P = particles_;
    const double R = kernel_.support(), h = kernel_.h();
    const Vec3 g = gravity::acceleration(config_.gravity);
    const double alpha = config_.av_alpha, beta = config_.av_beta, delta = config_.delta_sph;
    forEachParticle(P.size(), [&](std::size_t i) {
        double drho = 0.0;
        Vec3 acc = Vec3::Zero();
        std::int64_t pairs = 0;
        const double c0i = materials_[P.material[i]].c0;
        grid_.forEachNeighbor(P.x, i, R, [&](std::uint32_t j, const Vec3& xij, double r2) {
            if (j == i) return;
            ++pairs;
            const Vec3 gW = kernel_.gradW(xij, std::sqrt(r2));
            const Vec3 vij = P.v[i] - P.v[j];
            drho += continuity::pair(P.m[j], vij, gW);
            if (delta > 0.0) drho += density_diffusion::pair(delta, h, c0i, P.rho[i], P.rho[j], P.m[j], xij, r2, gW);
            const double pi = artificial_viscosity::pi(vij, xij, r2, h, soundSpeed_[i], soundSpeed_[j], P.rho[i],
                                                       P.rho[j], alpha, beta);
            acc += momentum::pair(P.m[j], pOverRho2_[i], pOverRho2_[j], sOverRho2_[i], sOverRho2_[j], pi, gW);
        });
        P.drho[i] = drho;
        P.a[i] = acc + g;
        pairCount_[i] = pairs;
    });
    std::int64_t total = 0;
    for (std::int64_t c : pairCount_) total += c;
    lastPairs_ = total;
}

void Solver::contactWalls(double dt) {
    Particles& P = particles_;
    const std::size_t nParts = partNames_.size();
    const std::size_t slots = std::size_t(omp_get_max_threads()) * nParts;
    if (partForceByThread_.size() < slots) partForceByThread_.resize(slots);  // thread count raised
    std::fill(partForceByThread_.begin(), partForceByThread_.end(), Vec3::Zero());
    const double rc = 0.5 * config_.particle_spacing, query = config_.particle_spacing;
    const auto n = static_cast<std::int64_t>(P.size());
#pragma omp parallel
    {
        Vec3* mine = partForceByThread_.data() + std::size_t(omp_get_thread_num()) * nParts;
#pragma omp for schedule(static)
        for (std::int64_t i = 0; i < n; ++i) {
            const surface_contact::Slave slave{P.x[i], P.v[i], P.m[i], rc, materials_[P.material[i]].bulkModulus()};
            Vec3 f = Vec3::Zero();
            for (std::size_t w = 0; w < walls_.size(); ++w) {
                walls_[w].forEachPartHit(P.x[i], query, [&](const SurfaceHit& hit) {
                    const Vec3 fh = surface_contact::force(walls_[w], hit, slave, dt, config_.contact);
                    f += fh;
                    mine[wallPartOffset_[w] + hit.part] -= fh;  // reaction on the structure
                });
            }
            if (config_.dim == 2) f.y() = 0.0;  // plane flow: rounding in the closest point must not push y off 0
            P.fc[i] = f;
            P.a[i] += f / P.m[i];
        }
    }
    for (std::size_t k = 0; k < nParts; ++k) {
        Vec3 total = Vec3::Zero();
        for (std::size_t t = 0; t * nParts < partForceByThread_.size(); ++t) total += partForceByThread_[t * nParts + k];
        state_.partForces[k] = total;
    }
}

}  // namespace sabo::solver
