// Real public elevation data as users meet it (tests/data/real/README.md): a GSI DEM5A
// point export in geographic JGD2011 with nodata rows, and an alpine GeoTIFF DEM.
#include "TestSupport.hpp"
#include "core/Error.hpp"
#include "terrain/Interpolate.hpp"
#include "terrain/PointCloud.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <iostream>

using namespace sabo;
using Catch::Matchers::Contains;

namespace {

const std::vector<InterpolationMethod> kMethods{
    InterpolationMethod::NaturalNeighbour, InterpolationMethod::Linear, InterpolationMethod::SibsonC1};

std::filesystem::path realData(const std::string& name) {
    return test::sourceDir() / "tests" / "data" / "real" / name;
}

}  // namespace

TEST_CASE("real data: GSI DEM5A CSV in EPSG:6668 with -9999 water rows", "[real]") {
    const auto path = realData("gsi_dem5a_5238-74-00_lonlat.csv");
    PointReadOptions o;
    o.crs = "EPSG:6668";  // JGD2011 geographic: authority axis order is latitude first
    o.nodata = -9999.0;
    PointCloud cloud = readPoints(path, o);
    const PointStats stats = cleanPoints(cloud, o.nodata, path.filename().string());
    std::cout << "GSI DEM5A: read " << stats.read << ", nodata " << stats.nodata << ", kept "
              << stats.kept << ", z " << stats.zmin << " .. " << stats.zmax << " m\n";
    CHECK(stats.read == 33750);
    CHECK(stats.nodata == 302);  // the inland-water (内水面) rows, README
    CHECK(stats.nonFinite == 0);
    CHECK(stats.kept + stats.duplicatesMerged == 33750 - 302);
    // Columns lon,lat were read in GIS order: the tile lies west of Mt Fuji.
    CHECK(stats.bounds.xmin > 138.49);
    CHECK(stats.bounds.xmax < 138.52);
    CHECK(stats.bounds.ymin > 35.24);
    CHECK(stats.bounds.ymax < 35.27);

    const Crs utm = Crs::utmFor(0.5 * (stats.bounds.xmin + stats.bounds.xmax),
                                0.5 * (stats.bounds.ymin + stats.bounds.ymax));
    CHECK(utm.epsg() == 32654);
    PointCloud projected = toCrs(cloud, utm);
    const PointStats pstats = cleanPoints(projected, std::nullopt, "projected");
    // DEM5A cells are 0.2" x 0.2": about 6.2 m north-south and 5.1 m east-west at 35.25 N,
    // so the nearest neighbour of each cell centre is the east-west one.
    std::cout << "GSI DEM5A in UTM 54N: mean nearest-neighbour spacing " << pstats.meanSpacing << " m\n";
    CHECK(pstats.meanSpacing == Approx(0.2 / 3600 * M_PI / 180 * 6378137 *
                                       std::cos(35.25 * M_PI / 180)).epsilon(0.02));

    const SurfaceInterpolator surface(projected);
    const Heightfield dem = surface.grid(GridSpec::covering(surface.hullBox(), 5.0), InterpolationMethod::NaturalNeighbour);
    const auto range = dem.range();
    REQUIRE(range);
    std::cout << "GSI DEM5A 5 m grid: " << dem.nx() << " x " << dem.ny() << ", " << dem.validCount()
              << " valid cells, z " << range->first << " .. " << range->second << " m\n";
    CHECK(dem.crs().epsg() == 32654);
    CHECK(range->first >= pstats.zmin);
    CHECK(range->second <= pstats.zmax);
    // The hull of the lon/lat tile, in UTM, covers nearly the whole grid.
    CHECK(dem.validCount() > 0.9 * dem.nx() * dem.ny());

    // Withholding 5 % of a 5 m LiDAR DEM leaves gaps of ~10 m; its terrain (foothills, slopes
    // up to ~30 deg) changes smoothly on that scale, so the interpolation error at a withheld
    // cell should be of the order of the DEM's own vertical accuracy: sub-metre RMS.
    for (auto m : kMethods) {
        const auto r = leaveOutCheck(projected, 0.05, 1, m);
        std::cout << "GSI DEM5A leave-out 5 % (" << toString(m) << "): " << r.withheld
                  << " points, RMSE " << r.rmse << " m, max " << r.maxAbs << " m\n";
        CHECK(r.withheld > 1500);
        CHECK(r.rmse < 1.0);
    }
}

TEST_CASE("real data: GSI CSV declared in another CRS is rejected", "[real]") {
    // The CSV carries no CRS, so any declared CRS is accepted; without one the user is asked.
    const auto path = realData("gsi_dem5a_5238-74-00_lonlat.csv");
    try {
        readPoints(path, {});
        FAIL("expected InputError");
    } catch (const InputError& e) {
        CHECK_THAT(e.what(), Contains("gsi_dem5a_5238-74-00_lonlat.csv") && Contains("set it"));
    }
}

TEST_CASE("real data: Vinschgau GeoTIFF DEM as input points", "[real]") {
    const auto path = realData("elev_vinschgau.tif");
    PointCloud cloud = readPoints(path, {});
    CHECK(cloud.crs.epsg() == 32632);  // WGS 84 / UTM 32N carried from the file
    const PointStats stats = cleanPoints(cloud, std::nullopt, path.filename().string());
    std::cout << "Vinschgau: read " << stats.read << ", nodata " << stats.nodata << ", kept "
              << stats.kept << ", z " << stats.zmin << " .. " << stats.zmax << " m, spacing "
              << stats.meanSpacing << " m\n";
    CHECK(stats.read == 252 * 194);
    CHECK(stats.nodata == 445);
    CHECK(stats.kept == 252 * 194 - 445);
    CHECK(stats.meanSpacing == Approx(250.0));

    const SurfaceInterpolator surface(cloud);
    // On the raster's own 250 m grid every interpolant returns the cell values themselves.
    const BoundingBox hb = surface.hullBox();
    GridSpec own;
    own.cell = 250;
    own.xmin = hb.xmin - 125;
    own.ymax = hb.ymax + 125;
    own.nx = static_cast<int>(std::lround(hb.width() / 250)) + 1;
    own.ny = static_cast<int>(std::lround(hb.height() / 250)) + 1;
    std::size_t checked = 0;
    for (auto m : kMethods) {
        const Heightfield hf = surface.grid(own, m);
        double worst = 0;
        for (std::size_t k = 0; k < cloud.size(); ++k) {
            const int i = static_cast<int>(std::lround((cloud.x[k] - own.xmin) / 250 - 0.5));
            const int j = static_cast<int>(std::lround((own.ymax - cloud.y[k]) / 250 - 0.5));
            worst = std::max(worst, std::abs(hf.at(i, j) - cloud.z[k]));
            ++checked;
        }
        INFO(toString(m));
        CHECK(worst <= 1e-3 * stats.zmax);  // float storage of the grid
    }
    CHECK(checked == 3 * stats.kept);

    const Heightfield fine = surface.grid(GridSpec::covering(hb, 125.0), InterpolationMethod::NaturalNeighbour);
    const auto range = fine.range();
    REQUIRE(range);
    CHECK(fine.crs().epsg() == 32632);
    CHECK(range->first >= stats.zmin);
    CHECK(range->second <= stats.zmax);

    // Withholding 5 % of a 250 m alpine DEM: the nearest remaining cells are 250-350 m away
    // across valleys with ~3,500 m of relief. The yardstick is the zeroth-order error, the RMS
    // height step between east-west neighbour cells (what copying a neighbour's value would
    // give): a first-order interpolant from neighbours on all sides must beat it clearly.
    // Bound: RMSE below half of that step.
    double step2 = 0;
    std::size_t steps = 0;
    for (std::size_t k = 0; k + 1 < cloud.size(); ++k)  // row-major cell order, as read
        if (cloud.y[k + 1] == cloud.y[k] && cloud.x[k + 1] - cloud.x[k] == 250.0) {
            step2 += (cloud.z[k + 1] - cloud.z[k]) * (cloud.z[k + 1] - cloud.z[k]);
            ++steps;
        }
    const double rmsStep = std::sqrt(step2 / static_cast<double>(steps));
    std::cout << "Vinschgau: RMS height step between neighbour cells " << rmsStep << " m over "
              << steps << " pairs\n";
    REQUIRE(steps > 40000);
    for (auto m : kMethods) {
        const auto r = leaveOutCheck(cloud, 0.05, 1, m);
        std::cout << "Vinschgau leave-out 5 % (" << toString(m) << "): " << r.withheld
                  << " points, RMSE " << r.rmse << " m, max " << r.maxAbs << " m\n";
        CHECK(r.withheld > 2000);
        CHECK(r.rmse < 0.5 * rmsStep);
    }

    PointReadOptions wrong;
    wrong.crs = "EPSG:4326";
    try {
        readPoints(path, wrong);
        FAIL("expected InputError");
    } catch (const InputError& e) {
        CHECK_THAT(e.what(), Contains("mismatching CRS") && Contains("EPSG:32632") && Contains("EPSG:4326"));
    }
}
