#pragma once
// Verlet-style triangle candidate lists of one RigidSurface, one list of `stride` slots per
// point (SPH particle or grain): RigidSurface::candidatesNear made at some position x0, valid
// while the point stays within the skin of x0, and then forEachPartHit over the list gives
// the hits of a bin query exactly (RigidSurface's contract: hits depend on the position
// alone). Shared by the SPH walls (Solver) and the grains' walls (DemStepper).
#include <algorithm>
#include <cstdint>
#include <vector>

#include "solver/walls/RigidSurface.hpp"

namespace sabo::solver {

class CandidateLists {
public:
    explicit CandidateLists(std::uint32_t stride = 16) : stride_(stride) {}

    std::uint32_t stride() const { return stride_; }
    void setStride(std::uint32_t s) { stride_ = s; }
    std::size_t size() const { return count_.size(); }
    void resize(std::size_t n) {
        triangles_.resize(n * stride_);
        count_.resize(n);
    }
    std::uint32_t count(std::size_t i) const { return count_[i]; }
    bool overflowed(std::size_t i) const { return count_[i] > stride_; }
    std::uint32_t longest() const { return count_.empty() ? 0 : *std::max_element(count_.begin(), count_.end()); }
    // Point i's triangles, count(i) of them (not overflowed(i)).
    const std::uint32_t* list(std::size_t i) const { return triangles_.data() + i * stride_; }

    // Point i's list, made at p: the triangles that can come within `radius` of any point
    // within `skin` of p. Returns its length (> stride: overflowed; the point then asks the
    // bins until its list is made again).
    std::uint32_t make(const RigidSurface& s, std::size_t i, const Vec3& p, double radius, double skin) {
        return count_[i] = s.candidatesNear(p, radius, skin, triangles_.data() + i * stride_, stride_);
    }

    // RigidSurface::forEachPartHit for point i at p, over its list (or the bins if it overflowed).
    template <class F>
    void forEachPartHit(const RigidSurface& s, std::size_t i, const Vec3& p, double radius, F&& f) const {
        if (overflowed(i)) return s.forEachPartHit(p, radius, f);
        const std::uint32_t* first = triangles_.data() + i * stride_;
        s.forEachPartHitAmong(p, radius, first, first + count_[i], f);
    }

    // The lists follow their points through a reordering: new point k is old point order[k]
    // (order may be a selection: the other points' lists are dropped). Uses scratch kept
    // between calls (no allocation once grown).
    void permute(const std::vector<std::uint32_t>& order) {
        scratchTriangles_.resize(order.size() * stride_);
        scratchCount_.resize(order.size());
        for (std::size_t k = 0; k < order.size(); ++k) {
            scratchCount_[k] = count_[order[k]];
            const std::uint32_t* from = triangles_.data() + std::size_t(order[k]) * stride_;
            std::copy(from, from + std::min(scratchCount_[k], stride_), scratchTriangles_.data() + k * stride_);
        }
        triangles_.swap(scratchTriangles_);
        count_.swap(scratchCount_);
    }

private:
    std::uint32_t stride_;
    std::vector<std::uint32_t> triangles_, count_;
    std::vector<std::uint32_t> scratchTriangles_, scratchCount_;
};

}  // namespace sabo::solver
