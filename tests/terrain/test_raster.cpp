// GeoTIFF round trip, slope/hillshade of analytic surfaces, contours of a plane.
#include "TestSupport.hpp"
#include "terrain/Contours.hpp"
#include "terrain/Derivatives.hpp"
#include "core/Error.hpp"
#include "terrain/Raster.hpp"
#include "terrain/gdal/Gdal.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>

using namespace sabo;

namespace {

// z = a x + b y + c sampled at cell centres of a grid in UTM 52N.
Heightfield plane(double a, double b, double c, int nx = 40, int ny = 30, double cell = 2.0) {
    GridSpec g{551000.0, 3141800.0, cell, nx, ny};
    Heightfield hf(g, Crs::fromUserInput("EPSG:32652"));
    for (int j = 0; j < ny; ++j)
        for (int i = 0; i < nx; ++i)
            hf.at(i, j) = static_cast<float>(a * (g.centreX(i) - g.xmin) + b * (g.centreY(j) - g.ymin()) + c);
    return hf;
}

}  // namespace

TEST_CASE("GeoTIFF round trip keeps values, nodata, geotransform and CRS", "[raster]") {
    test::ScratchDir dir("raster");
    Heightfield hf = plane(0.1, -0.05, 120.0);
    hf.at(3, 4) = NAN;
    hf.at(0, 0) = NAN;
    writeGeoTiff(hf, dir / "dem.tif", {"elevation", "m", {{"SABO_TEST", "yes"}}, RasterType::Float32});
    REQUIRE_FALSE(std::filesystem::exists(dir / "dem.tif.tmp.tif"));

    const Heightfield back = readRaster(dir / "dem.tif");
    REQUIRE(back.nx() == hf.nx());
    REQUIRE(back.ny() == hf.ny());
    CHECK(back.geoTransform() == hf.geoTransform());
    CHECK(back.crs().sameAs(hf.crs()));
    CHECK(back.crs().epsg() == 32652);
    for (int j = 0; j < hf.ny(); ++j)
        for (int i = 0; i < hf.nx(); ++i) {
            if (!hf.valid(i, j)) CHECK_FALSE(back.valid(i, j));
            else CHECK(back.at(i, j) == hf.at(i, j));  // Float32 on both sides: exact
        }

    // The file itself says what a GIS needs: nodata, compression, registration.
    auto ds = gdal::openRaster((dir / "dem.tif").string());
    int has = 0;
    CHECK(ds->GetRasterBand(1)->GetNoDataValue(&has) == Heightfield::kNodata);
    CHECK(has);
    CHECK(std::string(ds->GetMetadataItem("COMPRESSION", "IMAGE_STRUCTURE")) == "DEFLATE");
    CHECK(std::string(ds->GetMetadataItem("SABO_REGISTRATION")).rfind("cell-centre", 0) == 0);
    CHECK(std::string(ds->GetRasterBand(1)->GetUnitType()) == "m");
}

TEST_CASE("Heightfield sampling is exact on a plane and undefined outside", "[raster]") {
    const Heightfield hf = plane(0.3, 0.2, 10.0);
    const auto& g = hf.grid();
    for (double fx : {0.01, 0.37, 0.5, 0.93})
        for (double fy : {0.02, 0.44, 0.98}) {
            // Inside the band between the outermost cell centres, bilinear is exact on a plane.
            const double x = g.centreX(0) + fx * (g.centreX(g.nx - 1) - g.centreX(0));
            const double y = g.centreY(g.ny - 1) + fy * (g.centreY(0) - g.centreY(g.ny - 1));
            auto z = hf.sample(x, y);
            REQUIRE(z);
            CHECK(*z == Approx(0.3 * (x - g.xmin) + 0.2 * (y - g.ymin()) + 10.0).epsilon(1e-6));
        }
    CHECK_FALSE(hf.sample(g.xmin - 1.0, g.ymax - 10.0));
    CHECK_FALSE(hf.sample(g.xmin + 10.0, g.ymax + 0.1));
}

TEST_CASE("Slope of a plane is atan of its gradient everywhere", "[raster]") {
    const double a = 0.3, b = -0.4;  // |grad| = 0.5
    const Heightfield s = slopeDegrees(plane(a, b, 50.0));
    const double expected = std::atan(0.5) * 180.0 / std::numbers::pi;
    double worst = 0;
    for (float v : s.values()) worst = std::max(worst, std::abs(v - expected));
    INFO("max slope error " << worst << " degrees");
    CHECK(worst < 1e-3);
}

TEST_CASE("Hillshade follows Lambert's law on planes", "[raster]") {
    const double zenith = 45.0 * std::numbers::pi / 180.0;
    // Flat ground: cos(zenith) everywhere.
    const Heightfield flat = hillshade(plane(0, 0, 5.0));
    CHECK(flat.at(10, 10) == Approx(1.0 + 254.0 * std::cos(zenith)).margin(0.01));
    // A slope facing north-west (the default light) is brighter than one facing south-east.
    const Heightfield towards = hillshade(plane(0.5, -0.5, 0.0));  // falls towards -x, +y: faces NW
    const Heightfield away = hillshade(plane(-0.5, 0.5, 0.0));
    CHECK(towards.at(10, 10) > flat.at(10, 10));
    CHECK(away.at(10, 10) < flat.at(10, 10));
    // Facing the light (falling towards north-west) with slope = zenith angle: fully lit.
    const double t = std::tan(zenith) / std::sqrt(2.0);
    CHECK(hillshade(plane(t, -t, 0.0)).at(5, 5) == Approx(255.0).margin(0.01));
}

TEST_CASE("Contours of a plane are straight lines at the right places", "[raster]") {
    test::ScratchDir dir("contours");
    // z = x - xmin: contour at level L is the vertical line x = xmin + L.
    const Heightfield hf = plane(1.0, 0.0, 0.0, 50, 20, 2.0);
    const auto lines = contourLines(hf, 10.0);
    // Levels 10..90 lie strictly inside the centres' range [1, 99].
    REQUIRE(lines.size() == 9);
    double worst = 0;
    for (const auto& c : lines)
        for (const Vec2& p : c.points) worst = std::max(worst, std::abs(p.x - hf.grid().xmin - c.level));
    INFO("max contour position error " << worst << " m");
    CHECK(worst < 1e-4);  // Float32 elevations near 100 m: ~1e-5 m resolution

    writeContours(lines, hf.crs(), dir / "contours.gpkg");
    auto ds = gdal::openVector((dir / "contours.gpkg").string());
    OGRLayer* layer = ds->GetLayerByName("contours");
    REQUIRE(layer);
    CHECK(layer->GetFeatureCount() == 9);
    REQUIRE(layer->GetSpatialRef());
    CHECK(std::string(layer->GetSpatialRef()->GetAuthorityCode(nullptr)) == "32652");
}

TEST_CASE("CRS parsing, labels and UTM zones", "[crs]") {
    CHECK(Crs::utmFor(129.53, 28.4).epsg() == 32652);   // Amami-Oshima
    CHECK(Crs::utmFor(138.5, 35.26).epsg() == 32654);   // west of Mt Fuji
    CHECK(Crs::utmFor(10.6, 46.6).epsg() == 32632);     // Vinschgau
    CHECK(Crs::utmFor(-70.0, -33.0).epsg() == 32719);   // southern hemisphere
    CHECK(Crs::fromUserInput("EPSG:4326").isGeographic());
    CHECK(Crs::fromUserInput("EPSG:32652").isProjected());
    CHECK(Crs::fromUserInput("EPSG:32652").label() == "EPSG:32652");
    CHECK_THROWS_AS(Crs::fromUserInput("EPSG:999999", "case.toml: terrain.crs"), InputError);
    CHECK_THROWS_WITH(Crs::fromUserInput("not a crs", "case.toml: terrain.crs"),
                      Catch::Contains("case.toml: terrain.crs") && Catch::Contains("not a crs"));
    CHECK_FALSE(Crs::fromUserInput("EPSG:32652").sameAs(Crs::fromUserInput("EPSG:32653")));
}

TEST_CASE("CRS transform round trip", "[crs]") {
    CrsTransform fwd(Crs::fromUserInput("EPSG:4326"), Crs::fromUserInput("EPSG:32652"));
    CrsTransform inv(Crs::fromUserInput("EPSG:32652"), Crs::fromUserInput("EPSG:4326"));
    // On the central meridian of zone 52 (129 E) at the equator: false easting, northing 0.
    double x = 129.0, y = 0.0;
    fwd.apply(x, y);
    CHECK(x == Approx(500000.0).margin(1e-6));
    CHECK(y == Approx(0.0).margin(1e-6));
    double lon = 129.53, lat = 28.4;
    double e = lon, n = lat;
    fwd.apply(e, n);
    inv.apply(e, n);
    CHECK(e == Approx(lon).margin(1e-9));
    CHECK(n == Approx(lat).margin(1e-9));
}
