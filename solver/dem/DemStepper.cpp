#include "solver/dem/DemStepper.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>

#include "solver/core/SoftConstraintStep.hpp"
#include "solver/dem/GrainContact.hpp"
#include "solver/dem/GrainLoop.hpp"
#include "core/Error.hpp"

namespace sabo::solver::dem {

DemStepper::DemStepper(DemParams params, std::vector<GrainMaterial> materials)
    : params_(std::move(params)), materials_(std::move(materials)) {
    params_.validate("dem");
    if (materials_.empty()) throw InputError("dem: at least one grain material is required");
    for (const auto& m : materials_) {
        m.validate("");
        bulk_.push_back(m.bulkModulus());
    }
}

int DemStepper::addWalls(TriangleSurface surface, const std::string& where) {
    if (ready_) throw std::logic_error("DemStepper::addWalls after initialize()");
    return walls_.add(std::move(surface), where);  // binned at initialize(), for the largest grain
}

void DemStepper::checkGrains(std::size_t from) const {
    const Grains& G = grains_;
    for (std::size_t i = from; i < G.size(); ++i) {
        const std::string what = "grain " + std::to_string(G.id[i]);
        if (!(G.radius[i] > 0.0) || !(G.m[i] > 0.0) || !(G.inertia[i] > 0.0))
            throw InputError(what + ": radius, mass and inertia must be > 0 (got radius " +
                             std::to_string(G.radius[i]) + " m)");
        if (G.material[i] < 0 || G.material[i] >= static_cast<int>(materials_.size()))
            throw InputError(what + ": material index " + std::to_string(G.material[i]) + " must be in [0, " +
                             std::to_string(materials_.size()) + ")");
        if (!G.x[i].allFinite() || !G.v[i].allFinite()) throw InputError(what + ": position and velocity must be finite");
    }
}

void DemStepper::liftPart(int part) {
    if (!ready_) throw std::logic_error("DemStepper::liftPart before initialize()");
    partLifted_.at(std::size_t(part)) = 1;
    forcesValid_ = false;  // the forces of the next sub-step must not hold the part's push
}

void DemStepper::initialize() {
    Grains& G = grains_;
    const std::size_t n = G.size();
    checkGrains(0);
    setScales(G.maxRadius());
    partForce_.assign(walls_.partNames().size(), Vec3::Zero());
    partImpulse_.assign(walls_.partNames().size(), Vec3::Zero());
    partLifted_.assign(walls_.partNames().size(), 0);
    if (!params_.wall_by_part.empty() && params_.wall_by_part.size() != walls_.partNames().size())
        throw InputError("DEM: " + std::to_string(params_.wall_by_part.size()) + " wall frictions for " +
                         std::to_string(walls_.partNames().size()) + " wall parts (give one per part, or none)");
    partFriction_ = params_.wall_by_part;
    if (partFriction_.empty())
        partFriction_.assign(walls_.partNames().size(), {params_.wall.friction, params_.wall.rolling_friction});
    history_.reset(n);
    wallHitPart_.assign(n * maxWallHits, -1);
    wallHitForce_.assign(n * maxWallHits, Vec3::Zero());
    grainOmega2_ = grainOmega2();
    xAtBuild_.clear();
    admitted_ = n;
    ready_ = true;
    forcesValid_ = false;
    wallCandidatesValid_ = false;
    updateContactDuration();  // every wall triangle until the lists are made
    rebuildNeighboursIfNeeded(std::numeric_limits<double>::infinity());
}

void DemStepper::setScales(double rMax) {
    rMax_ = rMax;
    skin_ = params_.skin * rMax_;
    wallQuery_ = rMax_ > 0.0 ? rMax_ + 0.5 * skin_ : 1.0;  // wall candidates: R + skin/2
    walls_.bin(wallQuery_);
}

void DemStepper::admitNewGrains() {
    if (!ready_) throw std::logic_error("DemStepper::admitNewGrains before initialize()");
    Grains& G = grains_;
    checkGrains(admitted_);
    if (!walls_.empty() && G.maxRadius() > wallQuery_)
        throw InputError("grain " + std::to_string(G.id.back()) + ": admitted grains may not exceed the radius the walls "
                         "were binned for at initialize() (" + std::to_string(wallQuery_) + " m)");
    rMax_ = std::max(rMax_, G.maxRadius());
    skin_ = params_.skin * rMax_;
    const std::size_t n = G.size();
    history_.addRows(n);
    wallHitPart_.resize(n * maxWallHits, -1);
    wallHitForce_.resize(n * maxWallHits, Vec3::Zero());
    admitted_ = n;
    grainOmega2_ = grainOmega2();
    xAtBuild_.clear();  // forces a grid rebuild; new grains start with zero force
    wallCandidatesValid_ = false;
    updateContactDuration();
    rebuildNeighboursIfNeeded(std::numeric_limits<double>::infinity());
}

DemState DemStepper::state() const {
    return {time_,       substeps_,           rebuilds_,       forcesValid_, xAtBuild_, neighbourStart_, neighbours_,
            partForce_,  history_.committed(), contactSubstep_, outflow_,     rMax_,     contactDuration_};
}

void DemStepper::resume(const DemState& s) {
    if (!ready_) throw std::logic_error("DemStepper::resume before initialize()");
    const std::size_t n = grains_.size();
    if (s.history.count.size() != n || s.neighbourStart.size() != n + 1 || s.partForce.size() != partForce_.size())
        throw std::invalid_argument("DemStepper::resume: the state does not match the grains or walls");
    time_ = s.time;
    substeps_ = s.substeps;
    rebuilds_ = s.rebuilds;
    forcesValid_ = s.forcesValid;
    xAtBuild_ = s.xAtBuild;
    neighbourStart_ = s.neighbourStart;
    neighbours_ = s.neighbours;
    partForce_ = s.partForce;
    contactSubstep_ = s.contactSubstep;  // 0 from an older checkpoint: set by the next advance
    outflow_ = s.outflow;
    if (s.radiusScale > 0.0 && s.radiusScale != rMax_) setScales(s.radiusScale);  // the largest grain has left
    history_.restore(s.history);
    buildWallCandidates();  // for the restored xAtBuild_
    // As saved: grains may have left since the lists were made (the bound keeps theirs).
    if (s.contactDuration > 0.0) contactDuration_ = s.contactDuration;
    // The cell grid is only read when the lists are rebuilt, which rebuilds it first.
}

// omega^2 = K_n / m_eff <= min(a_k, a_l) (1/m_k + 1/m_l) <= 2 max_k a_k / m_k with
// a = NORMK K R (or |NORMK|): a bound for every possible pair.
double DemStepper::grainOmega2() const {
    const Grains& G = grains_;
    double omega2 = 0.0;
    for (std::size_t i = 0; i < G.size(); ++i) {
        const double a = params_.normk < 0.0 ? -params_.normk : params_.normk * bulk_[G.material[i]] * G.radius[i];
        omega2 = std::max(omega2, 2.0 * a / G.m[i]);
    }
    return omega2;
}

// K_c / m_i over the triangles each grain can touch before the lists are made again: its
// candidate lists (a grain with none touches no wall), or every triangle of the wall where
// the lists are not in use. The penalty K_c = alpha K A / l_max grows with the triangle, so on
// a terrain meshed finer along the flow path than on the hillsides the far triangles, which
// no grain reaches, would otherwise set the step. The soft-constraint part of K_c
// (SOFSCL m / dt_c^2) needs no bound: it keeps omega h <= sqrt(SOFSCL) by construction.
double DemStepper::wallOmega2() const {
    const Grains& G = grains_;
    const DemWallParams& p = params_.wall;
    double omega2 = 0.0;
    for (std::size_t i = 0; i < G.size(); ++i) {
        for (std::size_t w = 0; w < walls_.size(); ++w) {
            const RigidSurface& s = walls_[w];
            double segment = s.maxSegment();
            if (wallCandidatesValid_ && !wallCandidates_[w].overflowed(i)) {
                const CandidateLists& c = wallCandidates_[w];
                if (c.count(i) == 0) continue;  // no triangle of this wall within reach
                segment = 0.0;
                for (std::uint32_t k = 0; k < c.count(i); ++k) segment = std::max(segment, s.segment(int(c.list(i)[k])));
            }
            const double kw = p.stiffness > 0.0 ? p.stiffness : p.penalty_alpha * bulk_[G.material[i]] * segment;
            omega2 = std::max(omega2, kw / G.m[i]);
        }
    }
    // The penalty rule's stiffness is max(segment, SOFSCL m / dt_c^2): its soft part resolves
    // a contact at omega h = sqrt(SOFSCL) by construction (0.32 at 0.1, ~10 sub-steps per
    // contact), so the segment part needs no finer step than that either: at
    // h = sqrt(SOFSCL) / omega_seg the two parts are equal. As an omega^2 for
    // criticalStep's step_fraction x pi / omega, when that is the looser bound.
    if (p.stiffness <= 0.0 && p.sofscl > 0.0) {
        const double resolved = std::numbers::pi * params_.step_fraction;  // omega h of criticalStep
        if (p.sofscl > resolved * resolved) omega2 *= resolved * resolved / p.sofscl;
    }
    return omega2;
}

void DemStepper::updateContactDuration() {
    const double omega2 = std::max(grainOmega2_, wallOmega2());
    contactDuration_ = omega2 > 0.0 ? std::numbers::pi / std::sqrt(omega2) : std::numeric_limits<double>::infinity();
}

std::size_t DemStepper::removeOutside(const OutflowBoundary& boundary) {
    Grains& G = grains_;
    const std::size_t n = G.size();
    keep_.clear();
    for (std::size_t i = 0; i < n; ++i) {
        if (boundary.outside(G.x[i])) {
            outflow_.add(G.m[i], sphereVolume(G.radius[i]));
            warnIfBelowFloor(boundary, G.x[i], G.id[i], "grain");
        } else {
            keep_.push_back(std::uint32_t(i));
        }
    }
    const std::size_t m = keep_.size();
    if (m == n) return 0;
    constexpr std::uint32_t gone = std::numeric_limits<std::uint32_t>::max();
    newIndex_.assign(n, gone);
    for (std::size_t k = 0; k < m; ++k) newIndex_[keep_[k]] = std::uint32_t(k);
    G.select(keep_);
    history_.select(keep_);
    if (xAtBuild_.size() == n) {
        for (std::size_t k = 0; k < m; ++k) xAtBuild_[k] = xAtBuild_[keep_[k]];
        xAtBuild_.resize(m);
    }
    // The Verlet lists, compacted in place (writes never overtake reads): a kept grain keeps
    // its kept partners in their order, renumbered. Still a superset of its contacts.
    if (neighbourStart_.size() == n + 1) {
        std::uint32_t written = 0, begin = neighbourStart_[0];
        for (std::size_t i = 0; i < n; ++i) {
            const std::uint32_t end = neighbourStart_[i + 1];
            if (newIndex_[i] != gone) {
                for (std::uint32_t q = begin; q < end; ++q)
                    if (newIndex_[neighbours_[q]] != gone) neighbours_[written++] = newIndex_[neighbours_[q]];
                neighbourStart_[newIndex_[i] + 1] = written;
            }
            begin = end;
        }
        neighbourStart_.resize(m + 1);
        neighbours_.resize(written);
    }
    for (CandidateLists& c : wallCandidates_)
        if (c.size() == n) c.permute(keep_);
    wallHitPart_.resize(m * maxWallHits);
    wallHitForce_.resize(m * maxWallHits);
    vNow_.resize(std::min(vNow_.size(), m));  // predicted afresh before the next contact pass
    wNow_.resize(std::min(wNow_.size(), m));
    admitted_ = m;
    return n - m;
}

int DemStepper::advance(double dt, int substeps) {
    if (!ready_) throw std::logic_error("DemStepper::advance before initialize()");
    if (grains_.size() != admitted_) throw std::logic_error("DemStepper::advance: call admitNewGrains() after adding grains");
    if (!(dt > 0.0)) throw std::invalid_argument("DemStepper::advance: dt must be > 0");
    if (grains_.size() == 0) {  // all have left (removeOutside): no forces on the walls
        time_ += dt;
        std::fill(partForce_.begin(), partForce_.end(), Vec3::Zero());
        return 0;
    }
    int n = substeps;
    if (n <= 0) {
        const double c = criticalStep();
        n = std::isfinite(c) ? std::max(1, static_cast<int>(std::ceil(dt / c * (1.0 - 1e-12)))) : 1;
    }
    double h = dt / n;
    // The soft constraint's sub-step (SoftConstraintStep.hpp): with h itself, a sudden cut
    // of the SPH step would stiffen the walls under the grains resting on the terrain as
    // 1 / h^2 at unchanged overlap.
    contactSubstep_ = soft_constraint::nextStep(contactSubstep_, h);
    if (!forcesValid_) {  // first pass: no old rate to predict the velocities with
        vNow_ = grains_.v;
        wNow_ = grains_.w;
        computeForces(h);
    }
    std::fill(partImpulse_.begin(), partImpulse_.end(), Vec3::Zero());
    const bool adaptive = substeps <= 0;
    double left = dt, kickH = 0.5 * h;
    for (int s = 0; s < n; ++s) {
        const double moved2 = kickDrift(kickH, h);
        rebuildNeighboursIfNeeded(moved2);
        computeForces(h);
        ++substeps_;
        left -= h;
        kickH = h;
        // New lists may bring a stiffer triangle within reach: the rest of dt in shorter
        // steps, the kick between the two lengths spanning half of each (leapfrog).
        if (adaptive && s + 1 < n && criticalStep() < h * (1.0 - 1e-12)) {
            const int rest = std::max(1, static_cast<int>(std::ceil(left / criticalStep() * (1.0 - 1e-12))));
            const double shorter = left / rest;
            kickH = 0.5 * (h + shorter);
            h = shorter;
            n = s + 1 + rest;
            contactSubstep_ = soft_constraint::nextStep(contactSubstep_, h);
        }
    }
    kick(0.5 * h);  // close the last step: velocities are synchronous with positions between advances
    time_ += dt;
    for (std::size_t p = 0; p < partForce_.size(); ++p) partForce_[p] = partImpulse_[p] / dt;
    return n;
}

void DemStepper::kick(double h) {
    Grains& G = grains_;
    const Vec3 g = params_.gravity;
    forEachGrain(G.size(), [&](std::size_t i) {
        G.v[i] += h * ((G.f[i] + G.fExt[i]) / G.m[i] + g);
        G.w[i] += h * (G.torque[i] / G.inertia[i]);
    });
}

// The closing half-kick of one leapfrog step and the opening one of the next are a single
// kick; it is fused with the drift, the velocity prediction of GrainContact.hpp and the
// largest displacement since the last neighbour build into one pass, because each parallel
// region costs a barrier (on a loaded machine, a wait for a descheduled thread).
double DemStepper::kickDrift(double kickH, double h) {
    Grains& G = grains_;
    const Vec3 g = params_.gravity;
    const auto n = static_cast<std::int64_t>(G.size());
    vNow_.resize(G.size());
    wNow_.resize(G.size());
    const bool tracked = xAtBuild_.size() == G.size();
    double moved2 = tracked ? 0.0 : std::numeric_limits<double>::infinity();
#pragma omp parallel for schedule(static) reduction(max : moved2) if (n >= minParallelGrains)
    for (std::int64_t i = 0; i < n; ++i) {
        const Vec3 a = (G.f[i] + G.fExt[i]) / G.m[i] + g, alpha = G.torque[i] / G.inertia[i];
        G.v[i] += kickH * a;
        G.w[i] += kickH * alpha;
        G.x[i] += h * G.v[i];
        vNow_[i] = G.v[i] + 0.5 * h * a;
        wNow_[i] = G.w[i] + 0.5 * h * alpha;
        if (tracked) moved2 = std::max(moved2, (G.x[i] - xAtBuild_[i]).squaredNorm());
    }
    return moved2;
}

void DemStepper::rebuildNeighboursIfNeeded(double moved2) {
    Grains& G = grains_;
    const bool rebuild = xAtBuild_.size() != G.size() || moved2 > 0.25 * skin_ * skin_;
    if (!rebuild || G.size() == 0) return;
    grid_.build(G.x, 2.0 * rMax_ + skin_);
    // Verlet lists: every j within R_i + R_j + skin now stays a candidate until some grain has
    // moved skin/2, so the force pass tests a few candidates per grain instead of every grain
    // in the 27 cells. Filled in grid order: deterministic.
    const std::size_t n = G.size();
    neighbourStart_.assign(n + 1, 0);
    auto visit = [&](std::size_t i, auto&& take) {
        const double ri = G.radius[i];
        grid_.forEachNear(G.x, G.x[i], ri + rMax_ + skin_, [&](std::uint32_t j, const Vec3&, double r2) {
            const double reach = ri + G.radius[j] + skin_;
            if (j != i && r2 < reach * reach) take(j);
        });
    };
    forEachGrain(n, [&](std::size_t i) {
        std::uint32_t c = 0;
        visit(i, [&](std::uint32_t) { ++c; });
        neighbourStart_[i + 1] = c;
    });
    for (std::size_t i = 0; i < n; ++i) neighbourStart_[i + 1] += neighbourStart_[i];
    neighbours_.resize(neighbourStart_[n]);
    forEachGrain(n, [&](std::size_t i) {
        std::uint32_t k = neighbourStart_[i];
        visit(i, [&](std::uint32_t j) { neighbours_[k++] = j; });
    });
    xAtBuild_ = G.x;
    ++rebuilds_;
    buildWallCandidates();
}

void DemStepper::buildWallCandidates() {
    const Grains& G = grains_;
    const std::size_t n = G.size();
    const double halfSkin = 0.5 * skin_;
    wallCandidatesValid_ = xAtBuild_.size() == n && G.maxRadius() + halfSkin <= wallQuery_;
    if (!wallCandidatesValid_) return updateContactDuration();  // grains admitted beyond the binned radius: search the bins
    wallCandidates_.resize(walls_.size());
    for (std::size_t w = 0; w < walls_.size(); ++w) {
        CandidateLists& c = wallCandidates_[w];
        for (;;) {
            c.resize(n);
            forEachGrain(n, [&](std::size_t i) { c.make(walls_[w], i, xAtBuild_[i], G.radius[i], halfSkin); });
            const std::uint32_t most = c.longest();
            if (most <= c.stride()) break;
            c.setStride(most + most / 4 + 1);  // a list overflowed: grow with margin and redo (rare)
        }
    }
    updateContactDuration();
}

double DemStepper::wallStiffness(std::size_t wall, int triangle, std::size_t i) const {
    const DemWallParams& p = params_.wall;
    if (p.stiffness > 0.0) return p.stiffness;
    const RigidSurface& s = walls_[wall];
    const double segment = p.penalty_alpha * bulk_[grains_.material[i]] * s.triangleArea(triangle) / s.triangleMaxEdge(triangle);
    return std::max(segment, p.sofscl * grains_.m[i] / (contactSubstep_ * contactSubstep_));
}

void DemStepper::computeForces(double h) {
    const Grains& G = grains_;
    while (!contactPass(h)) history_.grow();
    history_.commit();
    // Reaction on the structures, summed in grain order (deterministic).
    for (std::size_t i = 0; i < G.size(); ++i)
        for (int s = 0; s < G.wallContacts[i]; ++s)
            partImpulse_[wallHitPart_[i * maxWallHits + s]] -= h * wallHitForce_[i * maxWallHits + s];
    forcesValid_ = true;
}

bool DemStepper::contactPass(double h) {
    Grains& G = grains_;
    const DemParams& P = params_;
    const double zn = P.ndamp, zt = P.tdamp, zw = P.wall.damping;
    bool complete = true, tooManyWallHits = false;
    forEachGrain(G.size(), [&](std::size_t i) {
        history_.beginRow(i);
        Vec3 f = Vec3::Zero(), tq = Vec3::Zero();
        int grainContacts = 0, wallHits = 0;
        bool rowOk = true;
        const double ri = G.radius[i], ki = bulk_[G.material[i]];
        for (std::uint32_t q = neighbourStart_[i]; q < neighbourStart_[i + 1]; ++q) {
            const std::uint32_t j = neighbours_[q];
            const Vec3 d = G.x[i] - G.x[j];
            const double r2 = d.squaredNorm(), rsum = ri + G.radius[j];
            if (!(r2 < rsum * rsum) || r2 == 0.0) continue;
            const double r = std::sqrt(r2);
            const double mEff = effectiveMass(G.m[i], G.m[j]);
            ContactCoefficients c;
            c.kn = normalStiffness(P.normk, ki, ri, bulk_[G.material[j]], G.radius[j]);
            c.etan = dampingCoefficient(zn, mEff, c.kn);
            c.ks = P.sheark * c.kn;
            c.etas = dampingCoefficient(zt, mEff, c.ks);
            c.mu = P.friction;
            c.muR = P.rolling_friction;
            c.rEff = (ri * G.radius[j]) / (ri + G.radius[j]);
            c.iEff = (G.inertia[i] * G.inertia[j]) / (G.inertia[i] + G.inertia[j]);
            c.zetaR = zt;
            const ContactKinematics k{-d / r, rsum - r, ri, G.radius[j], {G.v[i] - G.v[j], G.w[i], G.w[j]},
                                      {vNow_[i] - vNow_[j], wNow_[i], wNow_[j]}};
            const ContactResult res = evaluateContact(k, c, history_.previous(i, G.id[j]), h);
            rowOk = history_.record(i, G.id[j], res.springs) && rowOk;
            f += res.force;
            tq += res.torque;
            ++grainContacts;
        }
        for (std::size_t w = 0; w < walls_.size(); ++w) {
            auto touch = [&](const SurfaceHit& hit) {
                const double overlap = ri - hit.distance;
                if (!(overlap > 0.0)) return;
                const int part = walls_.part(w, hit.part);
                if (partLifted_[part]) return;
                ContactCoefficients c;
                c.kn = wallStiffness(w, hit.triangle, i);
                c.etan = dampingCoefficient(zw, G.m[i], c.kn);
                c.ks = P.wall.sheark * c.kn;
                c.etas = dampingCoefficient(zw, G.m[i], c.ks);
                c.mu = partFriction_[part].friction;
                c.muR = partFriction_[part].rolling_friction;
                c.rEff = ri;
                c.iEff = G.inertia[i];
                c.zetaR = zw;
                // A spinning wall (TriangleSurface::spinOmega) moves at the contact point.
                const Vec3 vw = walls_[w].mesh().velocityAt(G.x[i] - hit.distance * hit.normal);
                const ContactKinematics k{-hit.normal, overlap, ri, 0.0, {G.v[i] - vw, G.w[i], Vec3::Zero()},
                                          {vNow_[i] - vw, wNow_[i], Vec3::Zero()}};
                const ContactResult res = evaluateContact(k, c, history_.previous(i, wallKey(part)), h);
                rowOk = history_.record(i, wallKey(part), res.springs) && rowOk;
                f += res.force;
                tq += res.torque;
                if (wallHits == maxWallHits) {  // cannot throw inside the parallel loop
#pragma omp atomic write
                    tooManyWallHits = true;
                    return;
                }
                wallHitPart_[i * maxWallHits + wallHits] = part;
                wallHitForce_[i * maxWallHits + wallHits] = res.force;
                ++wallHits;
            };
            if (wallCandidatesValid_)
                wallCandidates_[w].forEachPartHit(walls_[w], i, G.x[i], ri, touch);
            else
                walls_[w].forEachPartHit(G.x[i], ri, touch);
        }
        G.f[i] = f;
        G.torque[i] = tq;
        G.contacts[i] = grainContacts;
        G.wallContacts[i] = wallHits;
        if (!rowOk) {
#pragma omp atomic write
            complete = false;
        }
    });
    if (tooManyWallHits)
        throw std::runtime_error("dem: a grain touches more than " + std::to_string(maxWallHits) + " wall parts");
    return complete;
}

}  // namespace sabo::solver::dem
