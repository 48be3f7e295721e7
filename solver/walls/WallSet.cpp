#include "solver/walls/WallSet.hpp"

namespace sabo::solver {

int WallSet::add(TriangleSurface surface, const std::string& where) {
    surface.validate(where);
    const int first = static_cast<int>(partNames_.size());
    firstPart_.push_back(first);
    partNames_.insert(partNames_.end(), surface.partNames.begin(), surface.partNames.end());
    pending_.push_back(std::move(surface));
    where_.push_back(where);
    return first;
}

void WallSet::bin(double queryRadius) {
    if (queryRadius != radius_) {  // the binned ones again, from their own copy of the mesh
        std::vector<RigidSurface> again;
        for (std::size_t w = 0; w < binned_.size(); ++w) again.emplace_back(binned_[w].mesh(), queryRadius, where_[w]);
        binned_.swap(again);
        radius_ = queryRadius;
    }
    for (TriangleSurface& s : pending_) binned_.emplace_back(std::move(s), queryRadius, where_[binned_.size()]);
    pending_.clear();
}

bool WallSet::anySpinning() const {
    bool any = false;
    for (const auto& w : binned_) any = any || w.mesh().spinning();
    return any;
}

}  // namespace sabo::solver
