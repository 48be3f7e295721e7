#include "terrain/Contours.hpp"

#include "core/Error.hpp"
#include "terrain/gdal/Gdal.hpp"

#include <fmt/format.h>
#include <gdal_alg.h>

#include <cmath>

namespace sabo {
namespace {

// The heightfield as an in-memory GDAL raster (nodata = kNodata).
gdal::DatasetPtr memoryRaster(const Heightfield& dem) {
    auto ds = gdal::create("MEM", "", dem.nx(), dem.ny(), 1, GDT_Float32);
    auto gt = dem.geoTransform();
    ds->SetGeoTransform(gt.data());
    std::vector<float> buf(dem.values());
    for (float& v : buf)
        if (std::isnan(v)) v = Heightfield::kNodata;
    GDALRasterBand* band = ds->GetRasterBand(1);
    band->SetNoDataValue(Heightfield::kNodata);
    if (band->RasterIO(GF_Write, 0, 0, dem.nx(), dem.ny(), buf.data(), dem.nx(), dem.ny(),
                       GDT_Float32, 0, 0) != CE_None)
        throw std::runtime_error("contours: cannot fill the in-memory raster: " + gdal::takeLastError());
    return ds;
}

}  // namespace

std::vector<Contour> contourLines(const Heightfield& dem, double interval) {
    if (!(interval > 0)) throw InputError(fmt::format("contour interval must be > 0 (got {})", interval));
    auto raster = memoryRaster(dem);
    auto vec = gdal::createVector("Memory", "contours");
    OGRLayer* layer = vec->CreateLayer("contours", nullptr, wkbLineString, nullptr);
    OGRFieldDefn id("id", OFTInteger), elev("elevation_m", OFTReal);
    layer->CreateField(&id);
    layer->CreateField(&elev);
    gdal::StringList opts;
    opts.set("LEVEL_INTERVAL", fmt::format("{}", interval));
    opts.set("NODATA", fmt::format("{}", Heightfield::kNodata));
    opts.set("ID_FIELD", "0").set("ELEV_FIELD", "1");
    if (GDALContourGenerateEx(raster->GetRasterBand(1), OGRLayer::ToHandle(layer), opts.get(),
                              nullptr, nullptr) != CE_None)
        throw std::runtime_error("contour generation failed: " + gdal::takeLastError());

    std::vector<Contour> out;
    layer->ResetReading();
    for (auto& feature : *layer) {
        const OGRGeometry* geom = feature->GetGeometryRef();
        if (!geom) continue;
        const double level = feature->GetFieldAsDouble(1);
        auto addLine = [&](const OGRLineString* ls) {
            Contour c;
            c.level = level;
            for (int k = 0; k < ls->getNumPoints(); ++k) c.points.push_back({ls->getX(k), ls->getY(k)});
            if (c.points.size() >= 2) out.push_back(std::move(c));
        };
        const auto type = wkbFlatten(geom->getGeometryType());
        if (type == wkbLineString) addLine(geom->toLineString());
        else if (type == wkbMultiLineString)
            for (const OGRLineString* ls : *geom->toMultiLineString()) addLine(ls);
    }
    return out;
}

void writeContours(const std::vector<Contour>& contours, const Crs& crs, const std::filesystem::path& path) {
    const std::filesystem::path tmp = path.string() + ".tmp.gpkg";
    std::filesystem::remove(tmp);
    {
        auto ds = gdal::createVector("GPKG", tmp.string());
        OGRSpatialReference srs;
        if (!crs.empty()) srs = gdal::spatialRef(crs.wkt());
        OGRLayer* layer = ds->CreateLayer("contours", crs.empty() ? nullptr : &srs, wkbLineString, nullptr);
        if (!layer) throw std::runtime_error(tmp.string() + ": cannot create layer: " + gdal::takeLastError());
        OGRFieldDefn elev("elevation_m", OFTReal);
        layer->CreateField(&elev);
        if (layer->StartTransaction() != OGRERR_NONE)
            throw std::runtime_error(tmp.string() + ": cannot start a transaction: " + gdal::takeLastError());
        for (const Contour& c : contours) {
            OGRFeature feature(layer->GetLayerDefn());
            feature.SetField("elevation_m", c.level);
            OGRLineString ls;
            for (const Vec2& p : c.points) ls.addPoint(p.x, p.y);
            feature.SetGeometry(&ls);
            if (layer->CreateFeature(&feature) != OGRERR_NONE)
                throw std::runtime_error(tmp.string() + ": cannot write contour: " + gdal::takeLastError());
        }
        if (layer->CommitTransaction() != OGRERR_NONE)
            throw std::runtime_error(tmp.string() + ": cannot commit contours: " + gdal::takeLastError());
    }
    std::filesystem::rename(tmp, path);
}

}  // namespace sabo
