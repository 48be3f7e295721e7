#include "solver/walls/FluidWalls.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "solver/neighbors/CellGrid.hpp"
#include "solver/walls/SurfaceContact.hpp"
#include "solver/walls/BasalLaw.hpp"
#include "core/Error.hpp"

#include <fmt/format.h>

namespace sabo::solver {

int FluidWalls::add(TriangleSurface surface, double support, const std::string& where) {
    const int first = walls_.add(std::move(surface), where);
    // Mirror images reach 2h; the bins also serve the wall candidates, 2h + skin.
    walls_.bin(support * (1.0 + skinFraction));
    support_ = support;
    return first;
}

void FluidWalls::prepare(std::size_t n, const ContactParams& c) {
    const std::size_t parts = walls_.partNames().size();
    if (!c.basal_by_part.empty() && c.basal_by_part.size() != parts)
        throw InputError(fmt::format("solver: {} basal laws for {} wall parts (give one per part, or none)",
                                     c.basal_by_part.size(), parts));
    partLaw_.clear();
    for (std::size_t k = 0; k < parts; ++k) partLaw_.push_back(c.basalLaw(k));
    anyNoSlip_ = std::any_of(partLaw_.begin(), partLaw_.end(), [](const BasalLaw& b) { return b.noSlip(); });
    anyResists_ = std::any_of(partLaw_.begin(), partLaw_.end(), [](const BasalLaw& b) { return b.resists(); });
    anySpin_ = walls_.anySpinning();
    resize(n);
    if (anySpin_) std::fill(wallVelocity_.begin(), wallVelocity_.end(), Vec3::Zero());
    candidates_.resize(walls_.size(), CandidateLists(candidateStride));
    cacheAt_.clear();  // made afresh at the first findHits
}

void FluidWalls::resize(std::size_t n) {
    hitCount_.resize(n);
    hits_.resize(n * maxHits);
    force_.resize(n * maxHits);
    if (anySpin_) wallVelocity_.resize(n * maxHits, Vec3::Zero());
    imageCount_.resize(n);
    imageMask_.resize(n * maxImageSets);
}

// The candidate lists follow their particles through a reorder or a removal (making them
// afresh would be correct too, only slower).
void FluidWalls::permute(const std::vector<std::uint32_t>& order, std::size_t before) {
    if (cacheAt_.size() != before) return;
    cacheScratch_.resize(order.size());
    for (std::size_t k = 0; k < order.size(); ++k) cacheScratch_[k] = cacheAt_[order[k]];
    cacheAt_.swap(cacheScratch_);
    for (CandidateLists& c : candidates_) c.permute(order);
}

double FluidWalls::penaltyStepLimit(double mMin, double kbMax, const ContactParams& c) const {
    double dt = std::numeric_limits<double>::infinity();
    for (std::size_t w = 0; w < walls_.size(); ++w)
        for (int t = 0; t < static_cast<int>(walls_[w].mesh().triangles.size()); ++t) {
            const double k = c.penalty_alpha * kbMax * walls_[w].triangleArea(t) / walls_[w].triangleMaxEdge(t);
            if (k > 0.0) dt = std::min(dt, 0.3 * std::sqrt(mMin / k));
        }
    return dt;
}

void FluidWalls::findHits(const Particles& P, double support, int dim) {
    const std::size_t n = P.size();
    const double R = support, skin = skinFraction * R;
    if (cacheAt_.size() != n) cacheAt_.assign(n, Vec3::Constant(std::numeric_limits<double>::quiet_NaN()));
    for (CandidateLists& c : candidates_) c.resize(n);
    std::int64_t overflowed = 0;
    const auto total = static_cast<std::int64_t>(n);
#pragma omp parallel for schedule(dynamic, 512) reduction(+ : overflowed) if (total >= parallelMinParticles)
    for (std::int64_t ii = 0; ii < total; ++ii) {
        const auto i = static_cast<std::size_t>(ii);
        const Vec3 xi = P.x[i];
        if (!((xi - cacheAt_[i]).squaredNorm() <= skin * skin)) {  // moved off (or NaN: no list yet)
            for (std::size_t w = 0; w < walls_.size(); ++w) {
                candidates_[w].make(walls_[w], i, xi, R, skin);
                overflowed += candidates_[w].overflowed(i) ? 1 : 0;
            }
            cacheAt_[i] = xi;
        }
        Hit* mine = &hits_[i * maxHits];
        int count = 0;
        for (std::size_t w = 0; w < walls_.size(); ++w) {
            auto keep = [&](const SurfaceHit& hit) {
                // Keep the nearest maxHits (insertion by |distance|, ties by arrival).
                int k = count < maxHits ? count++ : maxHits;
                if (k == maxHits && !(std::abs(hit.distance) < std::abs(mine[k - 1].hit.distance))) return;
                if (k == maxHits) k = maxHits - 1;
                while (k > 0 && std::abs(hit.distance) < std::abs(mine[k - 1].hit.distance)) {
                    mine[k] = mine[k - 1];
                    --k;
                }
                mine[k] = {hit, int(w)};
                if (dim == 2) {  // plane flow: a y component from rounding would grow
                    mine[k].hit.normal.y() = 0.0;  // (compressed lattices buckle out of plane)
                    mine[k].hit.normal.normalize();
                }
            };
            candidates_[w].forEachPartHit(walls_[w], i, xi, R, keep);
        }
        hitCount_[i] = std::uint8_t(count);
        if (anySpin_)
            for (int k = 0; k < count; ++k)
                wallVelocity_[i * maxHits + k] =
                    walls_[mine[k].wall].mesh().velocityAt(P.x[i] - mine[k].hit.distance * mine[k].hit.normal);
        // Image sets: every single plane, and combinations of mutually orthogonal planes.
        int images = 0;
        for (unsigned mask = 1; mask < (1u << count); ++mask) {
            bool orthogonal = true;
            for (int a = 0; a < count && orthogonal; ++a)
                for (int b = a + 1; b < count && orthogonal; ++b)
                    if (((mask >> a) & 1u) && ((mask >> b) & 1u))
                        orthogonal = std::abs(mine[a].hit.normal.dot(mine[b].hit.normal)) < mirror_wall::orthogonalTolerance;
            if (orthogonal) imageMask_[i * maxImageSets + images++] = std::uint8_t(mask);
        }
        imageCount_[i] = std::uint8_t(images);
    }
    // Lists too short for more than 1% of the particles (those used the bins): double them
    // and make all lists afresh at the next step.
    if (overflowed * 100 > total) {
        for (CandidateLists& c : candidates_)
            for (std::size_t i = 0; i < n; ++i)
                if (c.overflowed(i)) {
                    c.setStride(2 * c.stride());
                    break;
                }
        cacheAt_.clear();
    }
}

void FluidWalls::contact(Particles& P, const std::vector<MaterialParams>& materials, double rc, double dt,
                         const ContactParams& c, int dim, double g, double t, std::vector<Vec3>& partForces) {
    const auto n = static_cast<std::int64_t>(P.size());
#pragma omp parallel for schedule(static) if (n >= parallelMinParticles)
    for (std::int64_t i = 0; i < n; ++i) {
        const MaterialParams& mat = materials[P.material[i]];
        surface_contact::Slave slave{P.x[i], P.v[i], P.m[i], rc, mat.bulkModulus()};
        Vec3 f = Vec3::Zero();
        for (int k = 0; k < hitCount_[i]; ++k) {
            const std::size_t slot = std::size_t(i) * maxHits + k;
            if (anySpin_) slave.v = P.v[i] - wallVelocity_[slot];  // relative to a spinning wall
            // The slot held the mirror images' force (imageForces); it now holds the
            // hit's whole force, summed into the parts below.
            const auto& [hit, w] = hits_[slot];
            Vec3& fw = force_[slot];
            fw += surface_contact::force(walls_[w], hit, slave, dt, c);
            if (anyResists_) {
                const basal::Contact bed{slave.v, hit.normal, fw.dot(hit.normal), P.m[i], P.rho[i], hit.distance, support_};
                fw += basal::force(partLaw_[walls_.part(w, hit.part)], bed, g, t, dt);
            }
            f += fw;
        }
        // Plane flow: rounding in the closest point must not push y off 0 (a 2D run
        // with y != 0 cannot be resumed; tests/solver/test_io.cpp checkpoint test).
        if (dim == 2) f.y() = 0.0;
        P.fc[i] = f;
        P.a[i] += f / P.m[i];
    }
    // Reactions on the structures, summed in particle order: the same bits for any
    // thread count.
    std::fill(partForces.begin(), partForces.end(), Vec3::Zero());
    for (std::int64_t i = 0; i < n; ++i)
        for (int k = 0; k < hitCount_[i]; ++k) {
            const std::size_t slot = std::size_t(i) * maxHits + k;
            const auto& [hit, w] = hits_[slot];
            partForces[walls_.part(w, hit.part)] -= force_[slot];
        }
}

}  // namespace sabo::solver
