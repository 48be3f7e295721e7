#pragma once
// The rigid walls of a run for viewing next to the particles: walls.h5 (nodes n x 3 m,
// triangles t x 3 node indices, part t = index into the part_names attribute, '\n'-joined)
// and walls.xdmf, a triangle grid with the part index as a cell attribute, which
// ParaView opens alongside particles.xdmf.
#include <filesystem>
#include <vector>

#include "solver/walls/TriangleSurface.hpp"

namespace sabo::solver::io {

// Writes dir/walls.h5 and dir/walls.xdmf; part indices run over all surfaces in order
// (the order of Solver::partNames() when the surfaces were added in this order).
void writeWalls(const std::filesystem::path& dir, const std::vector<TriangleSurface>& surfaces);

}  // namespace sabo::solver::io
