// The DEM's edge (terrain/Interpolate, the rim peel): on the shipped Yohutagawa points the
// outermost cells of every side are as smooth as the interior, not mixed from survey points
// hundreds of metres apart along the convex hull.
#include "YohutagawaData.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <vector>

using namespace sabo;

namespace {

double median(std::vector<double> v) {
    if (v.empty()) return NAN;
    std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
    return v[v.size() / 2];
}

// |z(outermost valid cell) - z(the cell inward of it)| along each line of a side: side 0..3 =
// south, north, west, east. Lines whose outermost pair is not both valid are skipped.
std::vector<double> edgeSteps(const Heightfield& h, int side) {
    const int nx = h.nx(), ny = h.ny();
    std::vector<double> steps;
    const int lines = side < 2 ? nx : ny, depth = side < 2 ? ny : nx;
    for (int l = 0; l < lines; ++l) {
        auto cell = [&](int k, int& i, int& j) {  // k-th cell inward from the side
            if (side == 0) i = l, j = ny - 1 - k;  // row 0 is the north (GDAL order)
            if (side == 1) i = l, j = k;
            if (side == 2) i = k, j = l;
            if (side == 3) i = nx - 1 - k, j = l;
        };
        int k = 0, i = 0, j = 0;
        for (; k < depth; ++k) {
            cell(k, i, j);
            if (h.valid(i, j)) break;
        }
        if (k + 1 >= depth) continue;
        int i2 = 0, j2 = 0;
        cell(k + 1, i2, j2);
        if (h.valid(i2, j2)) steps.push_back(std::abs(double(h.at(i, j)) - double(h.at(i2, j2))));
    }
    return steps;
}

}  // namespace

TEST_CASE("the Yohutagawa DEM's outermost cells are as smooth as its interior", "[interpolate][yohutagawa]") {
    const Heightfield dem = test::yohutagawaDem(1.0);
    const int nx = dem.nx(), ny = dem.ny();
    std::vector<double> inside;  // north-south steps between valid neighbours, away from the rim
    for (int j = 5; j + 6 < ny; ++j)
        for (int i = 5; i + 5 < nx; ++i)
            if (dem.valid(i, j) && dem.valid(i, j + 1) && dem.valid(i, j - 5) && dem.valid(i, j + 6) &&
                dem.valid(i - 5, j) && dem.valid(i + 5, j))
                inside.push_back(std::abs(double(dem.at(i, j)) - double(dem.at(i, j + 1))));
    const double interior = median(inside);
    std::cout << "DEM edge steps (median, m): interior " << interior;
    const char* names[] = {"south", "north", "west", "east"};
    for (int side = 0; side < 4; ++side) {
        const std::vector<double> steps = edgeSteps(dem, side);
        const double m = median(steps);
        std::cout << ", " << names[side] << " " << m << " over " << steps.size() << " lines";
        INFO(names[side] << ": median outermost step " << m << " m, interior " << interior << " m");
        REQUIRE(steps.size() > 100);
        // The hillsides steepen towards the survey's edges, so "like the interior" is a
        // factor; before the rim peel the south side's was 15 times the interior's.
        CHECK(m <= 2.5 * interior);
    }
    std::cout << "\n";
    // Most of the grid keeps a value: the peel follows the survey's outline.
    CHECK(double(dem.validCount()) > 0.85 * nx * ny);
}
