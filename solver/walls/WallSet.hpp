#pragma once
// The rigid walls one solver meets: its surfaces, each binned for closest-point queries
// within one radius (RigidSurface), and their parts numbered across all surfaces in the
// order they were added (a hit on part k of surface w is global part part(w, k), the index
// into partNames() and into the per-part forces). The fluid's walls (FluidWalls) and the
// grains' (DemStepper) each hold one, added in the same order (CoupledSolver::addWalls).
#include <cstddef>
#include <string>
#include <vector>

#include "solver/walls/RigidSurface.hpp"

namespace sabo::solver {

class WallSet {
public:
    // Appends a surface (checked: throws sabo::InputError naming `where`); it is binned at
    // the next bin(). Returns the global index of its first part.
    int add(TriangleSurface surface, const std::string& where);
    // Bins every surface for queries within queryRadius > 0: those added since, and all of
    // them if the radius changed.
    void bin(double queryRadius);

    // The binned surfaces (all of them after bin()).
    std::size_t size() const { return binned_.size(); }
    bool empty() const { return binned_.empty(); }
    const RigidSurface& operator[](std::size_t w) const { return binned_[w]; }
    int part(std::size_t w, int localPart) const { return firstPart_[w] + localPart; }
    const std::vector<std::string>& partNames() const { return partNames_; }
    // A surface spins (TriangleSurface::spinOmega): contacts must read its velocity.
    bool anySpinning() const;

private:
    std::vector<TriangleSurface> pending_;  // added, not yet binned
    std::vector<std::string> where_;
    std::vector<RigidSurface> binned_;
    double radius_ = 0.0;  // the binned surfaces' query radius
    std::vector<int> firstPart_;
    std::vector<std::string> partNames_;
};

}  // namespace sabo::solver
