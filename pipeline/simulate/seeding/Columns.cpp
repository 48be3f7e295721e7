#include "pipeline/simulate/seeding/Columns.hpp"

#include <cmath>

namespace sabo::seeding {

std::vector<Column> latticeColumns(const Heightfield& dem, const std::vector<Ring>& polygon, double spacing,
                                   double clearance) {
    BoundingBox box;
    for (const Ring& r : polygon)
        for (Vec2 p : r) box.add(p);
    std::vector<Column> out;
    if (polygon.empty() || !(spacing > 0)) return out;
    const long i0 = static_cast<long>(std::floor(box.xmin / spacing)), i1 = static_cast<long>(std::ceil(box.xmax / spacing));
    const long j0 = static_cast<long>(std::floor(box.ymin / spacing)), j1 = static_cast<long>(std::ceil(box.ymax / spacing));
    const double h = spacing;
    for (long j = j1; j >= j0; --j)
        for (long i = i0; i <= i1; ++i) {
            const double x = (i + 0.5) * spacing, y = (j + 0.5) * spacing;
            if (!insidePolygon(polygon, {x, y})) continue;
            const auto z = dem.ground(x, y);
            if (!z) continue;
            // Slope by central differences where the neighbours exist (one-sided otherwise).
            auto dz = [&](double dx, double dy) {
                const auto a = dem.ground(x - dx, y - dy), b = dem.ground(x + dx, y + dy);
                if (a && b) return (*b - *a) / (2 * h);
                if (b) return (*b - *z) / h;
                if (a) return (*z - *a) / h;
                return 0.0;
            };
            const double gx = dz(h, 0), gy = dz(0, h);
            const double slope = std::hypot(gx, gy);
            out.push_back({x, y, *z, slope, *z + clearance * std::sqrt(1 + slope * slope)});
        }
    return out;
}

}  // namespace sabo::seeding
